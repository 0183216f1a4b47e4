// The robots `kpmp generate` places: the bundled scenes' disc, car and arm, each with the
// values its bundled scene has.
#include "generate/generate_layout.hpp"

namespace cli::generate
{
    namespace
    {
        const RobotTemplate kRobots[] = {
            {"disc", 0.3,
             [](double x, double y) {
                 return nlohmann::json{{"type", "disc"}, {"name", "robot"}, {"start", {x, y}}};
             },
             "# The holonomic disc of scenes/holonomic-push.ttl (the sources of its values are given there).\n"
             ":robot a owl:NamedIndividual, kp:Robot ;\n"
             "    kp:hasRadius \"0.2\"^^xsd:double ;\n"
             "    kp:hasMass \"2.0\"^^xsd:double ;\n"
             "    kp:hasFriction \"0.05\"^^xsd:double ;\n"
             "    kp:hasDynamicProperties :robot_dynamics .\n\n"
             ":robot_dynamics a owl:NamedIndividual, kp:DynamicProperties ;\n"
             "    kp:hasForceRangeMin \"0.0\"^^xsd:double ;\n"
             "    kp:hasForceRangeMax \"12.0\"^^xsd:double ;\n"
             "    kp:hasMaxForce \"40.0\"^^xsd:double ;\n"
             "    kp:hasMaxSpeed \"4.0\"^^xsd:double ;\n"
             "    kp:hasLinearDamping \"6.0\"^^xsd:double .\n\n"},
            {"car", 0.5,
             [](double x, double y) {
                 return nlohmann::json{{"type", "car"},
                                       {"name", "car"},
                                       {"start", {x, y, 0.0}},
                                       {"chassis", {{"length", 0.8}, {"width", 0.4}}},
                                       {"wheel_radius", 0.05},
                                       {"max_steer_angle", 0.5},
                                       {"max_steer_torque", 0.3},
                                       {"steer_friction", 0.05},
                                       {"max_lateral_impulse", 0.3},
                                       {"rolling_resistance", 2.0}};
             },
             "# The car of scenes/car-push.ttl and car-push.json (the sources of its values are given there).\n"
             ":car a owl:NamedIndividual, kp:Robot ;\n"
             "    kp:hasMass \"4.0\"^^xsd:double ;\n"
             "    kp:hasDynamicProperties :car_dynamics .\n\n"
             ":car_dynamics a owl:NamedIndividual, kp:DynamicProperties ;\n"
             "    kp:hasForceRangeMin \"0.0\"^^xsd:double ;\n"
             "    kp:hasForceRangeMax \"12.0\"^^xsd:double ;\n"
             "    kp:hasMaxForce \"40.0\"^^xsd:double ;\n"
             "    kp:hasMaxSpeed \"3.0\"^^xsd:double .\n\n"},
            {"arm", 0.06,
             [](double x, double y) {
                 using nlohmann::json;
                 const auto link = [](double length, double width, double mass, double lo, double hi, double start) {
                     return json{{"length", length}, {"width", width}, {"mass", mass}, {"limits", {lo, hi}},
                                 {"start", start}};
                 };
                 return json{{"type", "arm"},
                             {"name", "arm"},
                             {"base", {x, y}},
                             {"links",
                              {link(0.6, 0.06, 1.0, -0.2, 3.0, 1.3), link(0.5, 0.05, 0.8, -2.6, 2.6, 0.5),
                               link(0.35, 0.04, 0.5, -2.6, 2.6, 0.5)}},
                             {"effector", {{"length", 0.1}, {"width", 0.08}, {"mass", 0.2}}},
                             {"max_joint_torque", 8.0},
                             {"max_moment", 0.5},
                             {"joint_friction", 0.3},
                             {"max_joint_speed", 3.0}};
             },
             "# The arm of scenes/arm-push.ttl and arm-push.json (the sources of its values are given there).\n"
             ":arm a owl:NamedIndividual, kp:Robot ;\n"
             "    kp:hasDynamicProperties :arm_dynamics .\n\n"
             ":arm_dynamics a owl:NamedIndividual, kp:DynamicProperties ;\n"
             "    kp:hasForceRangeMin \"0.0\"^^xsd:double ;\n"
             "    kp:hasForceRangeMax \"4.0\"^^xsd:double ;\n"
             "    kp:hasMaxForce \"20.0\"^^xsd:double ;\n"
             "    kp:hasMaxSpeed \"1.5\"^^xsd:double .\n\n"},
        };
    }  // namespace

    const RobotTemplate *findRobot(const std::string &type)
    {
        for (const RobotTemplate &t : kRobots)
            if (type == t.type)
                return &t;
        return nullptr;
    }

    const RobotTemplate &defaultRobot()
    {
        return kRobots[0];
    }
}  // namespace cli::generate
