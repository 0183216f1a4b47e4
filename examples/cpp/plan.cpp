// Plans a scene with the C++ header and prints the path's end and figures.
//   plan SCENE [PLANNER]
#include <cstdio>

#include <kpmp/kpmp.hpp>

int main(int argc, char **argv)
{
    if (argc < 2)
    {
        std::fprintf(stderr, "usage: %s SCENE [PLANNER]\n", argv[0]);
        return 2;
    }
    try
    {
        const kpmp::Scene scene = kpmp::Scene::load(argv[1]);
        kpmp::Planner planner(scene, argc > 2 ? argv[2] : "", KPMP_MODE_KAPPA, 1);
        const kpmp::Solution s = planner.solve();
        const kpmp::Pose end = s.robotPoses().back();
        std::printf("%s: %s, %zu steps, %.1f s, power %.1f W, ends at (%.2f, %.2f)\n", scene.name().c_str(),
                    s.solved() ? "solved" : "not solved", s.metrics().path_steps, s.metrics().path_duration_s,
                    s.metrics().power, end.x, end.y);
        return s.solved() ? 0 : 1;
    }
    catch (const kpmp::Error &e)
    {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
}
