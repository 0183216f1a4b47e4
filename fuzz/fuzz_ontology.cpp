// Fuzzes the Turtle reader and the merge of semantic knowledge into a scene:
// the input is an ontology for the bundled holonomic scene.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "knowledge/ontology.hpp"
#include "knowledge/ontology_merge.hpp"
#include "loading/loaded_scene.hpp"

namespace
{
    // The holonomic scene's bodies, with every physical value left to the ontology.
    const char *kScene = R"({"format": "kpmp-scene", "version": 1, "name": "fuzz",
      "workspace": {"min": [0, 0], "max": [10, 6]},
      "robot": {"type": "disc", "name": "robot", "start": [1.5, 3.0]},
      "movable": [{"name": "blue_cube", "shape": {"type": "box"}, "pose": [5.0, 2.0, 0.0]},
                  {"name": "purple_cube", "shape": {"type": "box"}, "pose": [5.0, 4.0, 0.0]}],
      "goal": {"position": [8.5, 3.0], "tolerance": 0.3}})";
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    kpmp::Ontology ontology;
    try
    {
        // Local imports resolve against the bundled scenes, as a scene's ontology would.
        ontology.readTurtle(text, KPMP_SOURCE_DIR "/scenes/fuzz-input.ttl");
    }
    catch (const kpmp::Error &e)
    {
        if (e.status() >= 0 || std::string(e.what()).empty())
            std::abort();
        return 0;
    }
    kpmp::Scene scene = kpmp::readScene(kScene, ".");
    try
    {
        kpmp::completeFromOntology(scene, ontology);
        kpmp::checkScene(scene);
    }
    catch (const kpmp::Error &e)
    {
        if (e.status() >= 0 || std::string(e.what()).empty())
            std::abort();
    }
    return 0;
}
