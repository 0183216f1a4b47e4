// Fuzzes scene loading through the C ABI, the way a host program feeds it
// untrusted files. Invariants: no crash; a failure has a negative status, a
// message and no handle; a success answers every query.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "kpmp/kpmp.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    kpmp_scene *scene = nullptr;
    const kpmp_status st =
        kpmp_scene_load_string(&scene, reinterpret_cast<const char *>(data), size, KPMP_SOURCE_DIR "/scenes");
    if (st != KPMP_OK)
    {
        if (st >= 0 || scene != nullptr || kpmp_last_error()[0] == '\0')
            std::abort();
        return 0;
    }
    char *json = nullptr;
    if (kpmp_scene_knowledge_json(scene, &json) != KPMP_OK || json == nullptr || json[0] != '{')
        std::abort();
    kpmp_string_free(json);
    for (size_t i = 0; i < kpmp_scene_object_count(scene); ++i)
    {
        kpmp_object_info info;
        info.struct_size = sizeof info;
        if (kpmp_scene_object(scene, i, &info) != KPMP_OK || std::strlen(info.name) == 0)
            std::abort();
    }
    kpmp_scene_destroy(scene);
    return 0;
}
