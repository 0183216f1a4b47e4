// The semantic knowledge loader: the bundled ontology, and each way an
// ontology can be wrong, with the message that says so.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "knowledge/ontology.hpp"
#include "robustness/drawn_world.hpp"
#include "loading/loaded_scene.hpp"
#include "report/reports.hpp"
#include "robot/robot_model.hpp"

#include <nlohmann/json.hpp>

#include "cmocka_cxx.hpp"  // last: its macros clash with standard headers

using namespace kpmp;

namespace
{
    const std::string kDir = KPMP_SOURCE_DIR "/scenes";

    std::string readText(const std::string &path)
    {
        std::ifstream in(path);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    void replace(std::string &s, const std::string &from, const std::string &to)
    {
        const std::size_t at = s.find(from);
        assert_true(at != std::string::npos);
        s.replace(at, from.size(), to);
    }

    /// Loads the holonomic scene with its ontology text changed by `edit`; returns the error.
    template <typename Edit>
    Error loadWithOntology(Edit edit, std::string sceneEdit = "")
    {
        std::string ttl = readText(kDir + "/holonomic-push.ttl");
        replace(ttl, "<ontology/kpmp.ttl>", "<file://" + kDir + "/ontology/kpmp.ttl>");
        edit(ttl);
        const std::string path = "test_ontology_case.ttl";
        std::ofstream(path) << ttl;
        std::string json = readText(kDir + "/holonomic-push.json");
        replace(json, "\"holonomic-push.ttl\"", "\"" + path + "\"");
        if (!sceneEdit.empty())
            replace(json, "\"start\": [1.5, 3.0]", sceneEdit);
        try
        {
            loadScene(json, ".");
        }
        catch (const Error &e)
        {
            std::remove(path.c_str());
            return e;
        }
        std::remove(path.c_str());
        fail_msg("the scene loaded although the ontology was wrong");
        return Error(KPMP_OK, "");
    }

    void expect(const Error &e, kpmp_status status, const std::string &text)
    {
        if (e.status() != status || std::string(e.what()).find(text) == std::string::npos)
            fail_msg("got %d \"%s\", expected %d containing \"%s\"", e.status(), e.what(), status, text.c_str());
    }

    void test_bundled_ontology_gives_the_values(void **)
    {
        const auto ls = loadSceneFile(kDir + "/holonomic-push.json");
        const Scene &s = ls->scene;
        // Nothing of these is in the scene file: all come from the ontology.
        assert_true(s.robot.mass == 2.0 && s.robot.radius == 0.2 && s.robot.forceMax == 12.0);
        assert_true(s.robot.maxForce == 40.0 && s.robot.linearDamping == 6.0);
        assert_true(s.movable[1].mass == 4.0 && s.movable[1].groundFriction == 0.5);
        assert_true(s.movable[0].shape.width == 0.6 && s.movable[0].shape.depth == 0.6);
        // :Cube rdfs:subClassOf kp:FreeManipulatableObject: classified through the subclass chain.
        assert_int_equal(ls->knowledge.objects[0].objectClass, KPMP_OBJECT_FREE);
        assert_int_equal(ls->knowledge.objects[1].objectClass, KPMP_OBJECT_FREE);
        assert_true(std::fabs(ls->knowledge.objects[1].pushForce - 0.5 * 4.0 * 9.81) < 1e-12);
    }

    void test_missing_property_names_individual_and_property(void **)
    {
        const Error e = loadWithOntology([](std::string &t) {
            replace(t, "    kp:hasMass \"1.0\"^^xsd:double ;\n", "");
        });
        expect(e, KPMP_E_ONTOLOGY, "ontology individual 'blue_cube' lacks property kp:hasMass (needed for movable[0].mass)");
    }

    /// A value the ontology gives and the scene's checks refuse names the file,
    /// the line, the individual and the property, and the scene field it fills.
    void test_a_bad_ontology_value_names_file_line_individual_and_property(void **)
    {
        const Error e = loadWithOntology([](std::string &t) {
            replace(t, "    kp:hasMass \"1.0\"^^xsd:double ;\n", "    kp:hasMass \"-10.0\"^^xsd:double ;\n");
        });
        const std::string ttl = readText(kDir + "/holonomic-push.ttl");
        const std::size_t at = ttl.find("    kp:hasMass \"1.0\"^^xsd:double ;\n");
        const long line = 1 + std::count(ttl.begin(), ttl.begin() + static_cast<long>(at), '\n');
        expect(e, KPMP_E_SCENE, "ontology file './test_ontology_case.ttl' line " + std::to_string(line) +
                                    ": individual 'blue_cube' property kp:hasMass: must be in [0.001000, "
                                    "100000.000000], found -10.000000 (movable[0].mass)");
    }

    void test_an_unknown_property_is_an_error_with_the_nearest_name(void **)
    {
        const Error e = loadWithOntology([](std::string &t) {
            replace(t, "    kp:hasFriction \"0.5\"^^xsd:double ;\n    kp:hasGravity",
                    "    kp:hasFrction \"0.5\"^^xsd:double ;\n    kp:hasGravity");
        });
        expect(e, KPMP_E_ONTOLOGY, "individual 'blue_cube' property kp:hasFrction: not a property of kpmp's vocabulary "
                                   "(did you mean kp:hasFriction?)");
        expect(e, KPMP_E_ONTOLOGY, "ontology file './test_ontology_case.ttl' line ");
    }

    void test_an_unknown_class_is_named_as_a_class(void **)
    {
        // Not "the ontology has no individual": the individual is there, its class is not.
        const Error typed = loadWithOntology([](std::string &t) { replace(t, ", :Cube ;", ", kp:FreeObject ;"); });
        expect(typed, KPMP_E_ONTOLOGY, "individual 'blue_cube' is of class kp:FreeObject, which is not a class of "
                                       "kpmp's vocabulary (did you mean kp:FreeManipulatableObject?)");
        const Error sub = loadWithOntology([](std::string &t) {
            replace(t, "rdfs:subClassOf kp:FreeManipulatableObject", "rdfs:subClassOf kp:FreeObject");
        });
        expect(sub, KPMP_E_ONTOLOGY, "class 'Cube' is a subclass of kp:FreeObject, which is not a class of kpmp's "
                                     "vocabulary (did you mean kp:FreeManipulatableObject?)");
        const Error other = loadWithOntology([](std::string &t) { replace(t, ", :Cube ;", ", :Thing ;"); });
        expect(other, KPMP_E_ONTOLOGY, "ontology individual 'blue_cube' (movable[0]) is of no object class of kpmp's");
    }

    void test_wrong_type_is_rejected(void **)
    {
        const Error e = loadWithOntology([](std::string &t) {
            replace(t, "kp:hasMass \"4.0\"^^xsd:double", "kp:hasMass \"heavy\"^^xsd:string");
        });
        expect(e, KPMP_E_ONTOLOGY, "individual 'purple_cube' property kp:hasMass: expected a number");
    }

    void test_unknown_individual_is_rejected(void **)
    {
        const Error e = loadWithOntology([](std::string &t) {
            t += "\n:green_cube a owl:NamedIndividual, :Cube ; kp:hasMass \"1.0\"^^xsd:double .\n";
        });
        expect(e, KPMP_E_ONTOLOGY, "ontology individual 'green_cube' names no body of the scene");
    }

    void test_a_relative_import_climbs_from_the_importing_file(void **)
    {
        // A scene in import_case/deep/ whose ontology imports <../../base.ttl>,
        // loaded by a relative path: the import resolves against the importing
        // file's folder (the working directory here), whatever the path looks like.
        std::filesystem::create_directories("import_case/deep");
        std::ofstream("base.ttl") << readText(kDir + "/ontology/kpmp.ttl");
        std::string ttl = readText(kDir + "/holonomic-push.ttl");
        replace(ttl, "<ontology/kpmp.ttl>", "<../../base.ttl>");
        std::ofstream("import_case/deep/case.ttl") << ttl;
        std::string json = readText(kDir + "/holonomic-push.json");
        replace(json, "\"holonomic-push.ttl\"", "\"case.ttl\"");
        const auto ls = loadScene(json, "import_case/deep");
        assert_int_equal(ls->scene.movable.size(), 2);
        std::filesystem::remove_all("import_case");
        std::remove("base.ttl");
    }

    /// The holonomic scene with `statements` (Turtle) added to its ontology and the scene file
    /// edited by `edits` (pairs of text and replacement), loaded.
    std::shared_ptr<const LoadedScene> loadWithStatements(const std::string &statements,
                                                          const std::vector<std::pair<std::string, std::string>> &edits = {})
    {
        std::string ttl = readText(kDir + "/holonomic-push.ttl");
        replace(ttl, "<ontology/kpmp.ttl>", "<file://" + kDir + "/ontology/kpmp.ttl>");
        ttl += "\n" + statements + "\n";
        std::ofstream("test_statements_case.ttl") << ttl;
        std::string json = readText(kDir + "/holonomic-push.json");
        replace(json, "\"holonomic-push.ttl\"", "\"test_statements_case.ttl\"");
        for (const auto &[from, to] : edits)
            replace(json, from, to);
        return loadScene(json, ".");
    }

    /// The same with the scene's "reasoning" object replaced by `reasoning`.
    std::shared_ptr<const LoadedScene> loadWithReasoning(const std::string &individual, const std::string &reasoning)
    {
        return loadWithStatements(individual, {{"\"reasoning\": { \"alpha\": 0.5 }", "\"reasoning\": " + reasoning}});
    }

    void test_reasoning_settings_come_from_the_ontology_too(void **)
    {
        const std::string settings =
            ":tuning a owl:NamedIndividual, kp:ReasoningSettings ; kp:hasSteerShare \"0.4\"^^xsd:double ; "
            "kp:hasFreeSpaceHold \"2\"^^xsd:integer ; kp:hasReasoningRule \"paper\" .";
        // The ontology gives what the scene does not; agreeing values are fine.
        const auto ls = loadWithReasoning(settings, R"({ "alpha": 0.5, "steer_share": 0.4 })");
        const ReasoningSettings &k = ls->reasoner->knowledge().settings;
        assert_true(k.steerShare == 0.4);
        assert_int_equal(k.freeSpaceHold, 2);
        assert_false(k.chainPushes);
        assert_true(k.alpha == 0.5);
        assert_true(k.steerCone == 0.6);  // neither gives it: the default
        // The knowledge report shows every setting in effect, wherever it came from.
        const nlohmann::json report = nlohmann::json::parse(knowledgeToJson(*ls));
        const nlohmann::json &r = report.at("reasoning");
        assert_true(r.at("steer_share") == 0.4 && r.at("free_space_hold") == 2 && r.at("rule") == "paper");
        assert_true(r.at("steer_cone") == 0.6 && r.at("target_share") == 0.5 && r.at("alpha") == 0.5);
        assert_true(r.at("region_depth").get<double>() > 0.0);
        // A disagreement names both sides; a value out of range names the property.
        try
        {
            loadWithReasoning(settings, R"({ "steer_share": 0.5 })");
            fail_msg("a disagreeing steer_share loaded");
        }
        catch (const Error &e)
        {
            expect(e, KPMP_E_ONTOLOGY, "reasoning.steer_share: the scene says 0.5 but ontology individual 'tuning' has kp:hasSteerShare 0.4");
        }
        try
        {
            loadWithReasoning(":tuning a owl:NamedIndividual, kp:ReasoningSettings ; kp:hasSteerCone \"7\"^^xsd:double .", "{}");
            fail_msg("an out-of-range steer cone loaded");
        }
        catch (const Error &e)
        {
            expect(e, KPMP_E_ONTOLOGY, "individual 'tuning' property kp:hasSteerCone: 7 must be in [0, 3.14159265359]");
        }
        try
        {
            loadWithReasoning(":tuning a owl:NamedIndividual, kp:ReasoningSettings ; kp:hasReasoningRule \"greedy\" .", "{}");
            fail_msg("an unknown rule loaded");
        }
        catch (const Error &e)
        {
            expect(e, KPMP_E_ONTOLOGY, "kp:hasReasoningRule: \"greedy\" is not one of");
        }
        std::remove("test_statements_case.ttl");
    }

    Error spreadError(const std::string &statements, const std::vector<std::pair<std::string, std::string>> &edits = {})
    {
        try
        {
            loadWithStatements(statements, edits);
        }
        catch (const Error &e)
        {
            return e;
        }
        fail_msg("the scene loaded although its spreads were wrong");
        return Error(KPMP_OK, "");
    }

    const std::string kBlueMassSpread =
        ":blue_cube kp:hasMassSpread [ a kp:UniformSpread ; kp:hasLow 0.8 ; kp:hasHigh 1.2 ; kp:isRelative true ] .";

    /// The knowledge may say what it does not know exactly: an object's and the robot's spreads
    /// in the ontology are theirs, as in the scene, and worlds are drawn from them.
    void test_spreads_come_from_the_ontology_too(void **)
    {
        const auto ls = loadWithStatements(
            kBlueMassSpread + "\n:robot kp:hasPositionSpread [ a kp:GaussianSpread ; kp:hasStandardDeviation 0.005 ] .",
            // The scene-wide spreads fill what a body does not state, in the scene or its ontology.
            {{"\"movable\": [", R"("uncertainty": { "objects": { "mass": { "gaussian": 0.1, "relative": true } } }, "movable": [)"}});
        const Scene &s = ls->scene;
        const Spread &blue = s.movable[0].uncertainty.mass, &purple = s.movable[1].uncertainty.mass;
        assert_true(blue.kind == Spread::Kind::Uniform && blue.relative && blue.low == 0.8 && blue.high == 1.2);
        assert_true(purple.kind == Spread::Kind::Gaussian && purple.relative && purple.low == 0.1);
        assert_true(s.robot.uncertainty.position.kind == Spread::Kind::Gaussian && s.robot.uncertainty.position.low == 0.005);
        assert_false(s.robot.uncertainty.mass.given());
        // Drawn worlds take the blue cube's mass within ±20 % of the ontology's 1 kg.
        double lightest = 10.0, heaviest = 0.0;
        for (std::uint64_t k = 0; k < 40; ++k)
        {
            Scene drawn = s;
            drawScene(drawn, 7, k);
            lightest = std::min(lightest, drawn.movable[0].mass);
            heaviest = std::max(heaviest, drawn.movable[0].mass);
        }
        assert_true(lightest >= 0.8 && heaviest <= 1.2 && heaviest - lightest > 0.2);
        std::remove("test_statements_case.ttl");
    }

    void test_a_bad_spread_in_the_ontology_names_where_it_stands(void **)
    {
        // The scene's checks, naming the file, the line, the individual, the property and the field.
        Error e = spreadError(":blue_cube kp:hasMassSpread [ a kp:UniformSpread ; kp:hasLow 0.8 ; kp:hasHigh 20 ; kp:isRelative true ] .");
        expect(e, KPMP_E_SCENE, "individual 'blue_cube' property kp:hasMassSpread: factors of the nominal value must lie "
                                "in (0, 10] (movable[0].uncertainty.mass.uniform)");
        expect(e, KPMP_E_SCENE, "ontology file './test_statements_case.ttl' line ");
        e = spreadError(":blue_cube kp:hasPositionSpread [ a kp:GaussianSpread ; kp:hasStandardDeviation 0.01 ; kp:isRelative true ] .");
        expect(e, KPMP_E_SCENE, "a pose's spread is an offset, in m or rad, never relative (movable[0].uncertainty.position.relative)");
        e = spreadError(":blue_cube kp:hasMassSpread [ a kp:Spread ; kp:hasLow 0.8 ; kp:hasHigh 1.2 ] .");
        expect(e, KPMP_E_ONTOLOGY, "property kp:hasMassSpread: the spread must be of one class, kp:UniformSpread or kp:GaussianSpread");
        e = spreadError(":blue_cube kp:hasMassSpread [ a kp:UniformSpread ; kp:hasLow 0.8 ] .");
        expect(e, KPMP_E_ONTOLOGY, "property kp:hasMassSpread: the spread lacks kp:hasHigh (movable[0].uncertainty.mass)");
        e = spreadError(":blue_cube kp:hasMassSpread [ a kp:GaussianSpread ; kp:hasStandardDeviation 0.1 ; kp:hasLow 0.8 ] .");
        expect(e, KPMP_E_ONTOLOGY, "a kp:GaussianSpread has no kp:hasLow");
        e = spreadError(":blue_cube kp:hasMassSpread [ a kp:UniformSpread ; kp:hasLow 0.8 ; kp:hasHigh 1.2 ; kp:isRelative \"yes\" ] .");
        expect(e, KPMP_E_ONTOLOGY, "kp:isRelative: expected true or false (xsd:boolean)");
        // One source of truth: the object's own spread in the scene must agree with its ontology's.
        e = spreadError(kBlueMassSpread, {{"\"pose\": [5.0, 2.0, 0.0] }",
                                           R"("pose": [5.0, 2.0, 0.0], "uncertainty": { "mass": { "uniform": [0.5, 1.5] } } })"}});
        expect(e, KPMP_E_ONTOLOGY, "movable[0].uncertainty.mass: the scene says uniform [0.5, 1.5] but ontology individual "
                                   "'blue_cube' has kp:hasMassSpread uniform [0.8, 1.2] relative");
        std::remove("test_statements_case.ttl");
    }

    /// Each file's blank nodes are its own: the importing file's anonymous spread and the
    /// imported file's are two nodes, though the parser labels both its first.
    void test_blank_nodes_of_two_files_stay_apart(void **)
    {
        std::ofstream("spreads_part.ttl")
            << "@prefix : <urn:kpmp:scene:holonomic-push#> .\n@prefix kp: <urn:kpmp:ontology#> .\n"
               ":purple_cube kp:hasMassSpread [ a kp:UniformSpread ; kp:hasLow 0.5 ; kp:hasHigh 1.5 ; "
               "kp:isRelative true ] .\n";
        const auto ls = loadWithStatements("<urn:kpmp:scene:holonomic-push> owl:imports <spreads_part.ttl> .\n" +
                                           kBlueMassSpread);
        const Spread &blue = ls->scene.movable[0].uncertainty.mass, &purple = ls->scene.movable[1].uncertainty.mass;
        assert_true(blue.low == 0.8 && blue.high == 1.2);
        assert_true(purple.low == 0.5 && purple.high == 1.5);
        std::remove("spreads_part.ttl");
        std::remove("test_statements_case.ttl");
    }

    /// A robot's kind refuses a spread it does not simulate wherever the spread is stated.
    void test_a_robot_spread_its_kind_refuses_names_the_ontology(void **)
    {
        std::string ttl = readText(kDir + "/car-push.ttl");
        replace(ttl, "<ontology/kpmp.ttl>", "<file://" + kDir + "/ontology/kpmp.ttl>");
        ttl += "\n:car kp:hasFrictionSpread [ a kp:UniformSpread ; kp:hasLow 0.8 ; kp:hasHigh 1.2 ; kp:isRelative true ] .\n";
        std::ofstream("test_car_spread_case.ttl") << ttl;
        std::string json = readText(kDir + "/car-push.json");
        replace(json, "\"car-push.ttl\"", "\"test_car_spread_case.ttl\"");
        try
        {
            loadScene(json, ".");
            fail_msg("a car with a floor friction spread loaded");
        }
        catch (const Error &e)
        {
            expect(e, KPMP_E_SCENE, "ontology file './test_car_spread_case.ttl' line ");
            expect(e, KPMP_E_SCENE, "individual 'car' property kp:hasFrictionSpread: a robot of kind \"car\" has no floor "
                                    "friction of its own to draw (uncertainty.robot.ground_friction)");
        }
        std::remove("test_car_spread_case.ttl");
    }

    void test_malformed_turtle_gives_line_and_column(void **)
    {
        const std::string marker = "kp:hasRadius \"0.2\"^^xsd:double ;";
        std::size_t line = 0;  // the marker's line in the bundled file
        const Error e = loadWithOntology([&](std::string &t) {
            line = 1 + static_cast<std::size_t>(std::count(t.begin(), t.begin() + t.find(marker), '\n'));
            replace(t, marker, marker + " ;; }");
        });
        expect(e, KPMP_E_PARSE, "test_ontology_case.ttl:" + std::to_string(line) + ":");
    }

    void test_scene_and_ontology_must_agree(void **)
    {
        const Error e = loadWithOntology([](std::string &) {}, "\"start\": [1.5, 3.0], \"mass\": 3.0");
        expect(e, KPMP_E_ONTOLOGY, "robot.mass: the scene says 3 but ontology individual 'robot' has kp:hasMass 2");
    }

    void test_a_manipulatable_class_is_required(void **)
    {
        const Error e = loadWithOntology([](std::string &t) { replace(t, ":purple_cube a owl:NamedIndividual, :Cube", ":purple_cube a owl:NamedIndividual"); });
        // Without a class it is no ObjectClassification individual: the message says so.
        expect(e, KPMP_E_ONTOLOGY, "ontology individual 'purple_cube' (movable[1]) is of no object class of kpmp's");
    }
}  // namespace

int main()
{
    const CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_ontology_gives_the_values),
        cmocka_unit_test(test_missing_property_names_individual_and_property),
        cmocka_unit_test(test_an_unknown_class_is_named_as_a_class),
        cmocka_unit_test(test_wrong_type_is_rejected),
        cmocka_unit_test(test_a_bad_ontology_value_names_file_line_individual_and_property),
        cmocka_unit_test(test_an_unknown_property_is_an_error_with_the_nearest_name),
        cmocka_unit_test(test_unknown_individual_is_rejected),
        cmocka_unit_test(test_malformed_turtle_gives_line_and_column),
        cmocka_unit_test(test_scene_and_ontology_must_agree),
        cmocka_unit_test(test_a_manipulatable_class_is_required),
        cmocka_unit_test(test_a_relative_import_climbs_from_the_importing_file),
        cmocka_unit_test(test_reasoning_settings_come_from_the_ontology_too),
        cmocka_unit_test(test_spreads_come_from_the_ontology_too),
        cmocka_unit_test(test_a_bad_spread_in_the_ontology_names_where_it_stands),
        cmocka_unit_test(test_a_robot_spread_its_kind_refuses_names_the_ontology),
        cmocka_unit_test(test_blank_nodes_of_two_files_stay_apart),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
