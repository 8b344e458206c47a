// gazelab-cli: the headless workstation. Verbs: sim, record, run, demo, check-lab, calibrate, skin, face, track, evaluate, vfoa, plot, bench.
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "cli/cli_args.h"
#include "cli/interrupt.h"
#include "config/key_value_file.h"

namespace {

using namespace gazelab::cli;

const char* kUsage = R"(gazelab-cli: GazeLab's headless workstation

usage: gazelab-cli VERB [options]     gazelab-cli VERB --help for a verb's options

verbs:
  sim        record a session of the simulated lab (sim capture KIND: a calibration capture;
             sim group: head-pose tracks of several people; sim walk: seed 000 Fig. 9's run)
  run        run a protocol (E1-E5) end to end on the simulated lab and record the session
  demo       record a short simulated session into a temporary folder and summarise it
  record     record whatever devices a lab file names (simulated, a Kinect through libfreenect, ...)
  check-lab  validate a lab file and list what it holds
  calibrate  camera, stereo, RGB-D, zoom-lens and robot-marker calibrations (calibrate --help)
  skin       the skin chroma chart (skin chart) and skin-colour face detection (skin detect)
  face       face landmarks (dlib), head pose, eyes and gaze in real photographs
  track      run face, head-pose and gaze tracking on a session's Kinect frames
  evaluate   gaze accuracy of a simulated session before and after bias correction
  vfoa       each person's visual focus of attention in head-pose tracks from any tracker
  plot       a session's figures as PNG (plot head: the active head's distance, zoom and vergence)
  bench      time the simulated lab (bench sim), the camera calibration (bench calibration),
             skin-colour face detection (bench skin), the gaze pipeline (bench gaze) or the
             real-image pipeline with dlib's landmarks (bench face PHOTO), a protocol run (bench run E1)
             the attention models (bench vfoa) or the active head's control (bench head)
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help") {
    std::fputs(kUsage, stdout);
    return argc < 2 ? 2 : 0;
  }
  const std::string verb = argv[1];
  // The verbs that stop at their next step on Ctrl-C; the others end at once, as any program.
  if (verb == "sim" || verb == "demo" || verb == "record" || verb == "run" || verb == "calibrate" || verb == "track" || verb == "evaluate") installInterruptHandlers();
  try {
    const Args a = parseArgs(argc, argv, 2, {"no-head-cameras", "fixed-head", "kinect-only", "png", "fix-aspect", "zero-tangent", "fix-k3", "fix-intrinsics", "realtime", "glasses", "force", "eyes", "online", "vfoa", "alone", "compare", "moving", "walker", "no-dlib"});
    // What each verb reads (its kinds and sub-verbs together); anything else is a typing error.
    static const std::map<std::string, std::vector<std::string>> kOptions = {
        {"sim", {"lab", "bias-deg", "remarks-every", "fixed-head", "no-head-cameras", "out", "participant", "png", "seconds", "seed", "fakenect", "focus-distance", "settings", "views",
                 "people", "objects", "moving", "walker", "rate"}},
        {"record", {"lab", "fixed-head", "no-head-cameras", "out", "participant", "png", "seconds", "seed", "fakenect"}},
        {"run", {"lab", "bias-deg", "age", "glasses", "handedness", "lab-file", "no-head-cameras", "number", "out", "participant", "png", "realtime", "seed", "sex"}},
        {"demo", {"lab", "bias-deg", "fixed-head", "no-head-cameras", "out", "participant", "png", "seconds", "seed"}},
        {"check-lab", {}},
        {"plot", {"out", "lab"}},
        {"bench", {"lab", "frames", "repeats", "seed", "images", "no-head-cameras", "minutes", "no-dlib"}},
        {"calibrate", {"lab", "board", "square", "images", "out", "pattern", "subpix-window", "fix-aspect", "zero-tangent", "fix-k3", "ros", "camera-name",
                       "fix-intrinsics", "left", "right", "left-pattern", "right-pattern", "force", "camera", "vergence-deg"}},
        {"skin", {"out", "published", "exposures", "sigma", "chart", "mask", "step", "threshold"}},
        {"evaluate", {"chart", "rgbd", "truth", "kinect-only", "folds", "out", "json", "profile", "method", "calibration-share", "outliers", "smooth", "vfoa", "vfoa-lag"}},
        {"track", {"chart", "rgbd", "from", "to", "kinect-only", "out", "overlay"}},
        {"face", {"fov", "model", "overlay", "upsample"}},
        {"vfoa", {"tracks", "targets", "model", "eyes", "online", "lag", "up", "out", "alpha-pan", "alpha-tilt", "reference-window", "prior-window",
                  "prior-shift", "alpha-h", "alpha-1", "alpha-2", "sigma-pan", "sigma-tilt", "sigma-eyes", "dwell", "eyes-confidence", "alone", "truth", "compare", "train", "speech", "train-speech"}},
    };
    if (const auto known = kOptions.find(verb); known != kOptions.end()) refuseUnknownOptions(a, verb, known->second);
    if (verb == "sim") return cmdSim(a);
    if (verb == "demo") return cmdDemo(a);
    if (verb == "check-lab") return cmdCheckLab(a);
    if (verb == "record") return cmdRecord(a);
    if (verb == "bench") return cmdBench(a);
    if (verb == "calibrate") return cmdCalibrate(a);
    if (verb == "skin") return cmdSkin(a);
    if (verb == "evaluate") return cmdEvaluate(a);
    if (verb == "track") return cmdTrack(a);
    if (verb == "face") return cmdFace(a);
    if (verb == "run") return cmdRun(a);
    if (verb == "vfoa") return cmdVfoa(a);
    if (verb == "plot") return cmdPlot(a);
    std::fprintf(stderr, "gazelab-cli: unknown verb '%s'\n\n%s", verb.c_str(), kUsage);
    return 2;
  } catch (const gazelab::FileError& e) {
    std::fprintf(stderr, "gazelab-cli: the file was refused:\n%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gazelab-cli: %s\n", e.what());
    return 1;
  }
}
