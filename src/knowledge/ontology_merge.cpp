#include "knowledge/ontology_merge.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/spelling.hpp"
#include "knowledge/ontology.hpp"
#include "knowledge/ontology_individual.hpp"
#include "knowledge/vocabulary_check.hpp"
#include "robot/robot_kind.hpp"
#include "scene/reasoning_fields.hpp"
#include "scene/uncertainty_json.hpp"

namespace kpmp
{
    namespace
    {
        const std::string &ns()
        {
            return vocab::kNs;
        }

        /// One source of truth: take the ontology's value where the scene has
        /// none, insist on agreement where both have one, fail where neither has.
        using Sources = std::map<std::string, std::string>;

        void merge(double &sceneValue, double ontologyValue, const std::string &scenePath, const Individual &ind,
                   const std::string &property, Sources &sources)
        {
            if (isUnset(ontologyValue))
            {
                if (isUnset(sceneValue))
                    throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + ind.name() + "' lacks property kp:" +
                                                     property + " (needed for " + scenePath + ")");
                return;
            }
            if (isUnset(sceneValue))
            {
                sceneValue = ontologyValue;
                sources[scenePath] = ind.where(property);
                return;
            }
            const double scale = std::max({1.0, std::fabs(sceneValue), std::fabs(ontologyValue)});
            if (std::fabs(sceneValue - ontologyValue) > 1e-9 * scale)
                throw Error(KPMP_E_ONTOLOGY, scenePath + ": the scene says " + ontologyNumber(sceneValue) + " but ontology individual '" +
                                                 ind.name() + "' has kp:" + property + " " + ontologyNumber(ontologyValue));
        }

        /// The scene body each object individual stands for.
        std::map<std::string, std::string> individualsByName(const Ontology &o, const Scene &scene)
        {
            std::set<std::string> bodies{scene.robot.name};
            for (const FixedObject &f : scene.fixed)
                bodies.insert(f.name);
            for (const MovableObject &m : scene.movable)
                bodies.insert(m.name);
            std::map<std::string, std::string> byName;
            for (const std::string &iri : o.individuals())
            {
                const bool isObject = o.isA(iri, ns() + "ObjectClassification");
                const bool isRobot = o.isA(iri, ns() + "Robot");
                if (!isObject && !isRobot)
                    continue;
                const std::string name = Ontology::localName(iri);
                if (!bodies.count(name))
                    throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + name +
                                                     "' names no body of the scene (unknown individual)");
                if (!byName.emplace(name, iri).second)
                    throw Error(KPMP_E_ONTOLOGY, "two ontology individuals are named '" + name + "'");
            }
            return byName;
        }

        DeclaredClass classify(const Individual &ind)
        {
            const bool fixed = ind.isA("FixedObject");
            const bool free = ind.isA("FreeManipulatableObject");
            const bool constrained = ind.isA("ConstraintOrientedManipulatableObject");
            if (fixed + free + constrained > 1)
                throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + ind.name() +
                                                 "' is in more than one of FixedObject, FreeManipulatableObject, "
                                                 "ConstraintOrientedManipulatableObject");
            return fixed ? DeclaredClass::Fixed : free ? DeclaredClass::Free : constrained ? DeclaredClass::Constrained
                                                                                          : DeclaredClass::Unset;
        }

        MotionAxis axisOf(const Individual &ind)
        {
            const std::string c = ind.link("hasManipulationConstraint");
            if (c.empty())
                return MotionAxis::None;
            if (c == ns() + "AlongXAxis")
                return MotionAxis::X;
            if (c == ns() + "AlongYAxis")
                return MotionAxis::Y;
            throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + ind.name() +
                                             "' property kp:hasManipulationConstraint: expected kp:AlongXAxis or "
                                             "kp:AlongYAxis, found <" + c + ">");
        }

        void completeMovable(MovableObject &m, std::size_t index, const Individual &ind, Sources &sources)
        {
            const std::string p = "movable[" + std::to_string(index) + "]";
            merge(m.mass, ind.number("hasMass"), p + ".mass", ind, "hasMass", sources);
            merge(m.groundFriction, ind.number("hasFriction"), p + ".ground_friction", ind, "hasFriction", sources);
            if (m.shape.type == ShapeType::Box)
            {
                merge(m.shape.width, ind.number("hasWidth"), p + ".shape.width", ind, "hasWidth", sources);
                merge(m.shape.depth, ind.number("hasDepth"), p + ".shape.depth", ind, "hasDepth", sources);
            }
            else if (m.shape.type == ShapeType::Circle)
                merge(m.shape.radius, ind.number("hasRadius"), p + ".shape.radius", ind, "hasRadius", sources);

            const DeclaredClass declared = classify(ind);
            if (declared == DeclaredClass::Unset && m.declared == DeclaredClass::Unset)
                throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + ind.name() +
                                                 "' has no ObjectClassification class (needed for " + p + ".class)");
            if (declared != DeclaredClass::Unset && m.declared != DeclaredClass::Unset && declared != m.declared)
                throw Error(KPMP_E_ONTOLOGY, p + ".class: the scene and ontology individual '" + ind.name() + "' disagree");
            if (declared != DeclaredClass::Unset)
                m.declared = declared;
            const MotionAxis axis = axisOf(ind);
            if (axis != MotionAxis::None && m.axis != MotionAxis::None && axis != m.axis)
                throw Error(KPMP_E_ONTOLOGY, p + ".axis: the scene and ontology individual '" + ind.name() + "' disagree");
            if (axis != MotionAxis::None)
                m.axis = axis;
        }

        /// For a value only some robots need: merged when either side gives it.
        void mergeOptional(double &sceneValue, double ontologyValue, const std::string &scenePath,
                           const Individual &ind, const std::string &property, Sources &sources)
        {
            if (!isUnset(ontologyValue) || !isUnset(sceneValue))
                merge(sceneValue, ontologyValue, scenePath, ind, property, sources);
        }

        void completeRobot(Robot &r, const Ontology &o, const Individual &ind, Sources &sources)
        {
            // What each kind needs (a disc its size, mass and floor friction; a car its mass) must be given.
            const RobotKind &kind = *r.kind;
            (kind.needsMass ? merge : mergeOptional)(r.mass, ind.number("hasMass"), "robot.mass", ind, "hasMass", sources);
            (kind.needsGroundFriction ? merge : mergeOptional)(r.groundFriction, ind.number("hasFriction"),
                                                               "robot.ground_friction", ind, "hasFriction", sources);
            (kind.needsRadius ? merge : mergeOptional)(r.radius, ind.number("hasRadius"), "robot.radius", ind,
                                                       "hasRadius", sources);
            const std::string dyn = ind.link("hasDynamicProperties");
            if (dyn.empty())
                throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + ind.name() +
                                                 "' lacks property kp:hasDynamicProperties (the robot's force and speed limits)");
            const Individual d(o, dyn);
            merge(r.forceMin, d.number("hasForceRangeMin"), "robot.force_range[0]", d, "hasForceRangeMin", sources);
            merge(r.forceMax, d.number("hasForceRangeMax"), "robot.force_range[1]", d, "hasForceRangeMax", sources);
            merge(r.maxForce, d.number("hasMaxForce"), "robot.max_force", d, "hasMaxForce", sources);
            merge(r.maxSpeed, d.number("hasMaxSpeed"), "robot.max_speed", d, "hasMaxSpeed", sources);
            mergeOptional(r.linearDamping, d.number("hasLinearDamping"), "robot.linear_damping", d, "hasLinearDamping", sources);
        }
    }  // namespace

    namespace
    {
        /// The ontology's spread properties, by the scene key of the spread each gives.
        struct SpreadProperty
        {
            const char *key, *property;
            Spread BodyUncertainty::*spread;
        };
        constexpr SpreadProperty kSpreadProperties[] = {
            {"mass", "hasMassSpread", &BodyUncertainty::mass},
            {"ground_friction", "hasFrictionSpread", &BodyUncertainty::groundFriction},
            {"position", "hasPositionSpread", &BodyUncertainty::position},
            {"heading", "hasHeadingSpread", &BodyUncertainty::heading}};

        std::string describeSpread(const Spread &s)
        {
            const std::string relative = s.relative ? " relative" : "";
            return s.kind == Spread::Kind::Uniform ? "uniform [" + ontologyNumber(s.low) + ", " + ontologyNumber(s.high) + "]" + relative
                                                   : "gaussian " + ontologyNumber(s.low) + relative;
        }

        bool sameSpread(const Spread &a, const Spread &b)
        {
            const auto close = [](double x, double y) {
                return std::fabs(x - y) <= 1e-9 * std::max({1.0, std::fabs(x), std::fabs(y)});
            };
            return a.kind == b.kind && a.relative == b.relative && close(a.low, b.low) && close(a.high, b.high);
        }

        /// The spread the individual `node` (of class kp:UniformSpread or kp:GaussianSpread) states;
        /// `owner` links to it by `property`, filling the scene's `scenePath`.
        Spread readSpread(const Ontology &o, const std::string &node, const Individual &owner,
                          const std::string &property, const std::string &key, const std::string &scenePath)
        {
            const Individual n(o, node);
            const std::string where = owner.where(property);
            const bool uniform = n.isA("UniformSpread"), gaussian = n.isA("GaussianSpread");
            if (uniform == gaussian)
                throw Error(KPMP_E_ONTOLOGY, where + ": the spread must be of one class, kp:UniformSpread or "
                                                     "kp:GaussianSpread (" + scenePath + ")");
            const char *own = uniform ? "hasLow" : "hasStandardDeviation";
            const char *other = uniform ? "hasStandardDeviation" : "hasLow";
            if (n.has(other) || (!uniform && n.has("hasHigh")))
                throw Error(KPMP_E_ONTOLOGY, where + ": a kp:" + (uniform ? "UniformSpread" : "GaussianSpread") +
                                                 " has no kp:" + (n.has(other) ? other : "hasHigh") + " (" +
                                                 scenePath + ")");
            Spread s;
            s.kind = uniform ? Spread::Kind::Uniform : Spread::Kind::Gaussian;
            s.relative = n.flag("isRelative", false);
            s.low = n.number(own);
            s.high = uniform ? n.number("hasHigh") : 0.0;
            if (isUnset(s.low) || isUnset(s.high))
                throw Error(KPMP_E_ONTOLOGY, where + ": the spread lacks kp:" + (isUnset(s.low) ? own : "hasHigh") +
                                                 " (" + scenePath + ")");
            // The checks of the scene's own spreads, naming where the ontology says it.
            const SpreadProblem problem = spreadProblem(s, key);
            if (!problem.message.empty())
                throw Error(KPMP_E_SCENE, where + ": " + problem.message + " (" + scenePath + "." + problem.field + ")");
            return s;
        }

        /// A body's spreads from its individual, one source of truth as for every value: a spread
        /// the scene states for the body itself must agree; one the scene-wide "uncertainty.objects"
        /// gave gives way to the body's own.
        void completeSpreads(BodyUncertainty &b, const std::string &prefix, const Ontology &o, const Individual &ind,
                             Scene &scene)
        {
            for (const SpreadProperty &sp : kSpreadProperties)
            {
                const std::string node = ind.link(sp.property);
                if (node.empty())
                    continue;
                const std::string scenePath = prefix + sp.key;
                const Spread given = readSpread(o, node, ind, sp.property, sp.key, scenePath);
                Spread &spread = b.*sp.spread;
                const bool shared = scene.sharedSpreads.erase(scenePath) > 0;
                if (spread.given() && !shared && !sameSpread(spread, given))
                    throw Error(KPMP_E_ONTOLOGY, scenePath + ": the scene says " + describeSpread(spread) +
                                                     " but ontology individual '" + ind.name() + "' has kp:" +
                                                     sp.property + " " + describeSpread(given));
                spread = given;
                scene.ontologySources[scenePath] = ind.where(sp.property);
            }
        }
    }  // namespace

    void completeFromOntology(Scene &scene)
    {
        if (!scene.ontologyPath.empty())
            completeFromOntology(scene, Ontology::load(scene.ontologyPath));
    }

    namespace
    {
        /// The reasoning settings of the ontology's kp:ReasoningSettings individual
        /// (at most one), merged with the scene's "reasoning" like every other value.
        void completeReasoning(Scene &scene, const Ontology &o)
        {
            std::vector<std::string> found;
            for (const std::string &iri : o.individuals())
                if (o.isA(iri, ns() + "ReasoningSettings"))
                    found.push_back(iri);
            if (found.empty())
                return;
            if (found.size() > 1)
                throw Error(KPMP_E_ONTOLOGY, "the ontology has " + std::to_string(found.size()) +
                                                 " kp:ReasoningSettings individuals ('" + Ontology::localName(found[0]) +
                                                 "', '" + Ontology::localName(found[1]) + "'), expected at most one");
            const Individual ind(o, found[0]);
            for (const ReasoningField &f : reasoningFields())
            {
                const double v = ind.number(f.property);
                if (isUnset(v))
                    continue;
                const std::string where = ind.where(f.property);
                if (v < f.min || v > f.max || (f.integer() && v != std::floor(v)))
                    throw Error(KPMP_E_ONTOLOGY, where + ": " + ontologyNumber(v) + " must be " +
                                                     (f.integer() ? "a whole number " : "") + "in [" + ontologyNumber(f.min) +
                                                     ", " + ontologyNumber(f.max) + "]");
                const std::string scenePath = std::string("reasoning.") + f.key;
                if (scene.reasoningGiven.count(f.key))
                {
                    double given = f.get(scene.reasoning);
                    merge(given, v, scenePath, ind, f.property, scene.ontologySources);  // agreement, or an error naming both
                }
                f.set(scene.reasoning, v);
                scene.ontologySources[scenePath] = ind.where(f.property);
            }
            const std::string rule = ind.text(ReasoningRuleField::property);
            if (rule.empty())
                return;
            if (rule != "chain" && rule != "paper")
                throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + ind.name() + "' property kp:" +
                                                 ReasoningRuleField::property + ": \"" + rule +
                                                 "\" is not one of \"chain\", \"paper\"");
            const bool chain = ReasoningRuleField::chainPushes(rule);
            if (scene.reasoningGiven.count(ReasoningRuleField::key) && scene.reasoning.chainPushes != chain)
                throw Error(KPMP_E_ONTOLOGY, std::string("reasoning.rule: the scene says \"") +
                                                 (scene.reasoning.chainPushes ? "chain" : "paper") +
                                                 "\" but ontology individual '" + ind.name() + "' has kp:" +
                                                 ReasoningRuleField::property + " \"" + rule + "\"");
            scene.reasoning.chainPushes = chain;
        }
    }  // namespace

    void completeFromOntology(Scene &scene, const Ontology &o)
    {
        checkVocabulary(o);
        completeReasoning(scene, o);
        const std::map<std::string, std::string> byName = individualsByName(o, scene);

        const auto robot = byName.find(scene.robot.name);
        if (robot == byName.end())
            throw Error(KPMP_E_ONTOLOGY, "the ontology has no individual '" + scene.robot.name + "' of class kp:Robot");
        completeRobot(scene.robot, o, Individual(o, robot->second), scene.ontologySources);
        completeSpreads(scene.robot.uncertainty, "uncertainty.robot.", o, Individual(o, robot->second), scene);

        for (std::size_t i = 0; i < scene.movable.size(); ++i)
        {
            MovableObject &m = scene.movable[i];
            const auto it = byName.find(m.name);
            if (it == byName.end())
            {
                for (const std::string &iri : o.individuals())
                    if (Ontology::localName(iri) == m.name)
                        throw Error(KPMP_E_ONTOLOGY, "ontology individual '" + m.name + "' (movable[" + std::to_string(i) +
                                                         "]) is of no object class of kpmp's (kp:FreeManipulatableObject, "
                                                         "kp:ConstraintOrientedManipulatableObject, kp:FixedObject or a "
                                                         "subclass of one)");
                throw Error(KPMP_E_ONTOLOGY, "the ontology has no individual '" + m.name + "' (movable[" +
                                                 std::to_string(i) + "])");
            }
            completeMovable(m, i, Individual(o, it->second), scene.ontologySources);
            completeSpreads(m.uncertainty, "movable[" + std::to_string(i) + "].uncertainty.", o,
                            Individual(o, it->second), scene);
        }
        for (std::size_t i = 0; i < scene.fixed.size(); ++i)
        {
            const auto it = byName.find(scene.fixed[i].name);
            if (it == byName.end())
                continue;  // walls need no individual
            const DeclaredClass c = classify(Individual(o, it->second));
            if (c != DeclaredClass::Fixed && c != DeclaredClass::Unset)
                throw Error(KPMP_E_ONTOLOGY, "fixed[" + std::to_string(i) + "]: the scene lists '" + scene.fixed[i].name +
                                                 "' as fixed but the ontology makes it manipulatable");
        }
    }
}  // namespace kpmp
