"""The table of scenes. Every entry has NAME (file name without .gltf), DESCRIPTION (one line, also written to
asset.extras.description), FEATURE (for scenes/README.md) and build() -> sglib.gltf.Document."""
from . import demos_basic, demos_color, demos_fragment, demos_gltf, demos_spot, demos_state, demos_switches, room

SCENES = room.SCENES + demos_basic.SCENES + demos_spot.SCENES + demos_color.SCENES + demos_switches.SCENES + demos_state.SCENES + demos_gltf.SCENES + demos_fragment.SCENES

_names = [s.NAME for s in SCENES]
assert len(_names) == len(set(_names)), "scene names must be unique"
