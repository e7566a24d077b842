#include "compare/bench_run.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "scene/camera.h"
#include "io/error.h"
#include "scene/frame_timing.h"
#include "image/image.h"
#include "job/render_job.h"
#include "reference/reference_renderer.h"
#include "vk/headless_renderer.h"

namespace lampa::bench {
namespace {

constexpr double kMs = 1e-3;  // microseconds -> milliseconds

// The process's peak resident size so far (VmHWM), in MiB; 0 where /proc is missing.
double peakRssMib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return double(std::stol(line.substr(6))) / 1024.0;
    return 0;
}

Stat statOf(const std::vector<double>& ms) {
    return {median(ms), ms.empty() ? 0 : *std::min_element(ms.begin(), ms.end())};
}

double timedMs(const std::function<void()>& f) {
    const Stopwatch clock;
    f();
    return clock.elapsedUs() * kMs;
}

// GL_LIGHTING off for the scene and every node block, and back: the unlit twin of the same geometry.
class LightingSwitch {
public:
    explicit LightingSwitch(Scene& scene) : scene_(scene), scene0_(scene.gl.lighting) {
        for (const NodeState& s : scene.nodeStates) nodes0_.push_back(s.lighting);
    }
    void set(bool lit) {
        scene_.gl.lighting = lit && scene0_;
        for (size_t i = 0; i < scene_.nodeStates.size(); ++i)
            scene_.nodeStates[i].lighting = lit ? nodes0_[i] : std::optional<bool>(false);
    }

private:
    Scene& scene_;
    bool scene0_;
    std::vector<std::optional<bool>> nodes0_;
};

size_t triangleCount(const Scene& scene) {
    size_t n = 0;
    for (const DrawItem& d : scene.draws) n += scene.primitives[size_t(d.primitive)].indices.size() / 3;
    return n;
}

// The cameras a scene is measured from: --camera's one, or every camera (the auto-fit one when none).
std::vector<Camera> camerasOf(const Scene& scene, const std::string& choice) {
    if (!choice.empty()) return {selectCamera(scene, choice)};
    if (scene.cameras.empty()) return {autoFitCamera(scene)};
    return scene.cameras;
}

}  // namespace

BenchResult runBench(const std::vector<std::string>& scenes, const BenchOptions& o) {
    if (o.frames < 1 || o.warmup < 0) throw UsageError("bench: --frames must be >= 1 and --warmup >= 0");
    BenchResult result;
    result.options = o;
    std::unique_ptr<reference::ReferenceRenderer> ref;
    for (const std::string& path : scenes) {
        Startup st;
        st.scene = path;
        job::JobRequest request;
        request.scenePath = path;
        request.size = glm::ivec2(o.width, o.height);
        request.frame.width = o.width;
        request.frame.height = o.height;
        request.limits = o.limits;
        job::Job job;
        st.loadMs = timedMs([&] { job = job::prepareJob(request); });
        FrameSettings frame = job.frame;

        vk::ContextOptions vulkan = o.vulkan;
        vulkan.pipelineStatistics = o.vertexCount;
        vk::HeadlessRenderer lampa{vulkan};
        lampa.setScene(job.scene);
        const vk::StartupTimes s = lampa.startupTimes();
        st.instanceMs = s.instanceUs * kMs;
        st.deviceMs = s.deviceUs * kMs;
        st.uploadMs = s.uploadUs * kMs;
        const ViewSetup firstView = viewSetup(camerasOf(job.scene, o.camera).front(), frame.width, frame.height);
        ImageView first{};
        const double firstMs = timedMs([&] { first = lampa.renderInPlace(firstView, frame); });
        st.pipelineMs = lampa.lastFrameTimes().pipelineUs * kMs;
        st.firstFrameMs = firstMs - st.pipelineMs;
        st.encodeMs = timedMs([&] { (void)pngBytes(first); });
        st.readbackMs = lampa.timeReadbackUs() * kMs;
        if (result.device.empty()) {
            const vk::DeviceInfo d = lampa.deviceInfo();
            result.device = d.deviceName + ", " + d.driverInfo;
            result.lampaPeakRssMib = peakRssMib();
        }
        if (!ref) {
            st.referenceContextMs = timedMs([&] { ref = std::make_unique<reference::ReferenceRenderer>(); });
            result.reference = ref->info().glRenderer + ", " + ref->info().glVersion;
        }
        st.referenceFirstFrameMs = timedMs([&] { (void)ref->render(job.scene, firstView, frame); });
        result.startup.push_back(st);

        LightingSwitch lighting(job.scene);
        for (const Camera& cam : camerasOf(job.scene, o.camera)) {
            const ViewSetup view = viewSetup(cam, frame.width, frame.height);
            std::vector<double> lit, gl, unlit, plan, record, wait;
            // One iteration draws each of the three once; the order rotates so that none always follows
            // the same one (caches, the other's threads winding down).
            const std::function<void()> steps[3] = {
                [&] {
                    lit.push_back(timedMs([&] { (void)lampa.render(view, frame); }));
                    const vk::FrameTimes t = lampa.lastFrameTimes();
                    plan.push_back(t.planUs * kMs);
                    record.push_back(t.recordUs * kMs);
                    wait.push_back(t.submitWaitUs * kMs);
                },
                [&] { gl.push_back(timedMs([&] { (void)ref->render(job.scene, view, frame); })); },
                [&] {
                    lighting.set(false);
                    unlit.push_back(timedMs([&] { (void)lampa.render(view, frame); }));
                    lighting.set(true);
                }};
            for (int i = 0; i < o.warmup + o.frames; ++i) {
                for (int k = 0; k < 3; ++k) steps[(i + k) % 3]();
                if (i + 1 == o.warmup) lit.clear(), gl.clear(), unlit.clear(), plan.clear(), record.clear(), wait.clear();
            }
            CaseResult c;
            c.scene = path;
            c.camera = cam.name.empty() ? "(unnamed)" : cam.name;
            c.draws = job.scene.draws.size();
            c.triangles = triangleCount(job.scene);
            c.lampa = statOf(lit);
            c.reference = statOf(gl);
            c.unlit = statOf(unlit);
            c.planMs = median(plan);
            c.recordMs = median(record);
            c.waitMs = median(wait);
            // The ratio of each iteration's own pair (drawn within milliseconds of each other), then the
            // median of those: steadier than a ratio of medians while the machine's load drifts.
            std::vector<double> overRef, overUnlit;
            for (size_t i = 0; i < lit.size(); ++i) {
                if (gl[i] > 0) overRef.push_back(lit[i] / gl[i]);
                if (unlit[i] > 0) overUnlit.push_back(lit[i] / unlit[i]);
            }
            c.lampaOverReference = median(overRef);
            c.litOverUnlit = median(overUnlit);
            c.minOverMin = c.reference.minMs > 0 ? c.lampa.minMs / c.reference.minMs : 0;
            for (const DrawItem& d : job.scene.draws) {
                const Primitive& p = job.scene.primitives.at(size_t(d.primitive));
                if (!p.indices.empty()) c.vertices += p.vertices.size();
            }
            if (o.vertexCount) {  // after the timed frames: the queries change nothing they measured
                c.lampaVertexInvocations = lampa.vertexInvocations(view, frame);
                c.referenceVertexInvocations = ref->vertexInvocations(job.scene, view, frame);
            }
            result.cases.push_back(c);
        }
        if (lampa.validationMessageCount() > 0)
            throw DeviceError(std::to_string(lampa.validationMessageCount()) + " Vulkan validation message(s)");
    }
    result.peakRssMib = peakRssMib();
    return result;
}

}  // namespace lampa::bench
