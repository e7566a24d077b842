#!/usr/bin/env python3
"""Writes docs/schema/compare-results.schema.json and compare-image.schema.json: the JSON contract of
`lampa compare` (docs/ci.md). Every key is required and nothing else is allowed, so a key added or dropped
in tools/compare/compare_results.cpp without the schema fails tests/test_compare_schema (and a key that
changes meaning bumps schemaVersion there and here)."""
import json
import os
import sys

SCHEMA_VERSION = 3
D = "https://json-schema.org/draft/2020-12/schema"


def obj(props, description=None):
    o = {"type": "object", "properties": props, "required": sorted(props), "additionalProperties": False}
    if description:
        o["description"] = description
    return o


def nullable(s):
    return {"oneOf": [{"type": "null"}, s]}


INT = {"type": "integer"}
NAT = {"type": "integer", "minimum": 0}
NUM = {"type": "number"}
STR = {"type": "string"}
BOOL = {"type": "boolean"}
STATUS = {"enum": ["pass", "warn", "fail", "error"]}

max_delta = {"oneOf": [
    obj({"delta": {"const": 0}, "x": {"type": "null"}, "y": {"type": "null"}}),
    obj({"delta": {"type": "integer", "minimum": 1, "maximum": 255}, "x": NAT, "y": NAT}),
]}
image_diff_props = {
    "width": NAT, "height": NAT, "pixels": NAT, "differing": NAT,
    "fractionDiffering": {"type": "number", "minimum": 0, "maximum": 1},
    "overTolerance": NAT, "tolerance": {"type": "integer", "minimum": 0, "maximum": 255},
    "maxDelta": obj({c: {"$ref": "#/$defs/maxDelta"} for c in ["r", "g", "b", "a", "any"]}),
    "psnr": nullable(NUM),
}
defs = {
    "maxDelta": max_delta,
    "imageDiff": obj(image_diff_props, "One image compared with another (A -> B)."),
    "tieRule": obj({"tieRulePixels": NAT, "lightingPixels": NAT, "glOnlyMatchPixels": NAT}),
    "floatDiff": obj({"pixels": NAT, "bitIdentical": NAT, "percentBitIdentical": NUM, "maxAbs": NUM,
                      "maxUlp": NAT, "maxUlpAt": nullable(obj({"x": NAT, "y": NAT}))}),
    "pixel": obj({"x": NAT, "y": NAT, "delta": {"type": "array", "items": INT, "minItems": 4, "maxItems": 4}}),
    "coverage": obj({"frame": NAT, "firstCall": NAT, "lastCall": NAT, "calls": NAT, "draws": NAT,
                     "refusals": {"type": "array", "items": obj({"function": STR, "reason": STR, "count": NAT,
                                                                  "firstCall": NAT})},
                     "unlistedRefusals": NAT},
                    "Trace mode: what lampa refuses or skips in the frame (lampa trace-info --coverage)."),
}
ref = lambda name: {"$ref": "#/$defs/" + name}
diff_or_null = nullable(ref("imageDiff"))
case = obj({
    "name": {"type": "string", "pattern": "^[A-Za-z0-9._-]{1,255}$"},
    "scene": STR, "sceneIndex": nullable(NAT), "camera": nullable(STR), "cameraIndex": nullable(NAT),
    "frame": nullable(NAT), "status": STATUS, "message": nullable(STR), "sizeMismatch": BOOL,
    "width": nullable(NAT), "height": nullable(NAT),
    "vsVulkan": diff_or_null, "vsGl": diff_or_null, "glVsVulkanReference": diff_or_null,
    "tieRule": nullable(ref("tieRule")), "float": nullable(ref("floatDiff")),
    "vsGolden": diff_or_null, "golden": nullable(STR),
    "goldenUpdate": nullable({"enum": ["new", "changed", "unchanged"]}),
    "traceCall": nullable(NAT), "importedScene": nullable(STR),
    "vsSnapshot": diff_or_null, "glVsSnapshot": diff_or_null, "snapshotTieRule": nullable(ref("tieRule")),
    "tieRulePixels": nullable({"type": "array", "items": ref("pixel"), "maxItems": 1000}),
    "coverage": nullable(ref("coverage")),
    "approximate": nullable(dict(STR, description="The scene skipped calls (--skip-unsupported): never a plain pass.")),
    "timingsMs": obj({k: nullable(NUM) for k in ["lampa", "referenceGl", "referenceVulkan"]}),
    "validationMessages": NAT,
    "images": obj({k: nullable(STR) for k in ["lampa", "referenceGl", "referenceVulkan", "diffGl", "diffVulkan",
                                               "diffGolden", "snapshot", "diffSnapshot"]},
                  "Paths relative to the output folder; null when not written."),
}, "One scene x camera (x trace frame). Every key for every status; null where it does not apply.")
defs["case"] = case

results = obj({
    "schemaVersion": {"const": SCHEMA_VERSION}, "tool": {"const": "lampa compare"}, "lampaVersion": STR,
    "mode": {"enum": ["reference", "golden", "trace"]},
    "device": obj({k: nullable(STR) for k in ["vulkan", "vulkanDriver", "reference", "GL_RENDERER", "GL_VERSION"]}),
    "convention": nullable({"enum": ["both", "gl", "vulkan"]}),
    "goldenDir": nullable(STR), "trace": nullable(STR), "snapshotter": nullable(STR),
    "coverage": nullable(STR), "skipUnsupported": BOOL,
    "tolerance": {"type": "integer", "minimum": 0, "maximum": 255},
    "maxFraction": {"type": "number", "minimum": 0, "maximum": 1},
    "warnTolerance": {"type": "integer", "minimum": 0, "maximum": 255},
    "warnFraction": {"type": "number", "minimum": 0, "maximum": 1},
    "size": nullable(obj({"width": {"type": "integer", "minimum": 1}, "height": {"type": "integer", "minimum": 1}},
                         "--size; null: each scene's own viewport, else 512x512.")),
    "background": nullable({"type": "array", "items": {"type": "number", "minimum": 0, "maximum": 1},
                            "minItems": 4, "maxItems": 4}),
    "float": BOOL,
    "shard": obj({"index": {"type": "integer", "minimum": 1}, "count": {"type": "integer", "minimum": 1},
                  "totalCases": NAT}),
    "summary": obj({k: NAT for k in ["cases", "pass", "warn", "fail", "error", "approximate"]}),
    "cases": {"type": "array", "items": ref("case")},
})
results.update({"$schema": D, "$id": "https://lampa.invalid/schema/compare-results.schema.json",
                "title": "lampa compare scene suite: DIR/results.json (docs/ci.md)", "$defs": defs})

image_props = dict(image_diff_props)
image_props.update({
    "schemaVersion": {"const": SCHEMA_VERSION}, "tool": {"const": "lampa compare"}, "lampaVersion": STR,
    "a": STR, "b": STR, "channels": {"enum": ["rgb", "rgba"]}, "maxFraction": {"type": "number", "minimum": 0, "maximum": 1},
    "warnTolerance": {"type": "integer", "minimum": 0, "maximum": 255},
    "warnFraction": {"type": "number", "minimum": 0, "maximum": 1},
    "status": {"enum": ["pass", "warn", "fail"]}, "pass": BOOL, "message": nullable(STR),
    "firstDiffering": {"type": "array", "items": ref("pixel"), "maxItems": 10},
})
image = obj(image_props)
image.update({"$schema": D, "$id": "https://lampa.invalid/schema/compare-image.schema.json",
              "title": "lampa compare A.png B.png --json (docs/ci.md)",
              "$defs": {k: defs[k] for k in ["maxDelta", "pixel"]}})

out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "schema")
for name, schema in [("compare-results.schema.json", results), ("compare-image.schema.json", image)]:
    text = json.dumps(schema, indent=2, sort_keys=False) + "\n"
    path = os.path.join(out, name)
    if "--check" in sys.argv:
        if open(path).read() != text:
            sys.exit(f"{path} is not what tools/ci_contract/make_compare_schemas.py writes: run it")
    else:
        open(path, "w").write(text)
