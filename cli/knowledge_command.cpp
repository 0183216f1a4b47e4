// kpmp knowledge: prints the manipulation knowledge inferred from a scene's ontology.
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_common.hpp"

namespace cli
{
    int knowledgeCommand(const std::vector<std::string> &args)
    {
        std::string path;
        bool json = false;
        for (const std::string &a : args)
        {
            if (a == "--json")
                json = true;
            else if (!a.empty() && a[0] == '-')
                return usageError("unknown option " + a);
            else if (path.empty())
                path = a;
            else
                return usageError("more than one scene given");
        }
        if (path.empty())
            return usageError("knowledge needs a SCENE file");
        kpmp_scene *scene = nullptr;
        kpmp_status st = kpmp_scene_load_file(&scene, path.c_str());
        if (st != KPMP_OK)
            return libraryError(st);
        if (json)
        {
            char *text = nullptr;
            st = kpmp_scene_knowledge_json(scene, &text);
            if (st == KPMP_OK)
                std::printf("%s\n", text);
            kpmp_string_free(text);
        }
        else
        {
            std::printf("scene %s: %zu movable objects\n", kpmp_scene_name(scene), kpmp_scene_object_count(scene));
            for (size_t i = 0; i < kpmp_scene_object_count(scene); ++i)
            {
                kpmp_object_info info;
                info.struct_size = sizeof info;
                st = kpmp_scene_object(scene, i, &info);
                if (st != KPMP_OK)
                    break;
                std::printf("  %-16s %-26s mass %6.2f kg  mu %.2f  push force %7.2f N  %zu mRegions\n", info.name,
                            kpmp_object_class_name(info.object_class), info.mass, info.ground_friction, info.push_force,
                            info.region_count);
            }
            // The load's warnings, from the knowledge document (the C ABI's one place for them).
            char *text = nullptr;
            if (st == KPMP_OK && (st = kpmp_scene_knowledge_json(scene, &text)) == KPMP_OK)
                for (const auto &w : nlohmann::json::parse(text).at("warnings"))
                    std::printf("warning: %s\n", w.get<std::string>().c_str());
            kpmp_string_free(text);
        }
        kpmp_scene_destroy(scene);
        return st == KPMP_OK ? 0 : libraryError(st);
    }

}  // namespace cli
