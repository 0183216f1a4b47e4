#include "scene/uncertainty_json.hpp"

#include <cmath>

#include "core/error.hpp"
#include "scene/scene_parser.hpp"

namespace kpmp
{
    namespace
    {
        /// What one quantity may take, and what a spread of it may say.
        struct Quantity
        {
            const char *key;
            double lowest, highest;  ///< the quantity's own range (an offset's, for poses)
            bool mayBeRelative;
            Spread BodyUncertainty::*spread;  ///< where a body's spread of it is kept
        };

        const Quantity kMass{"mass", 1e-3, limits::kMaxMass, true, &BodyUncertainty::mass};
        const Quantity kFriction{"ground_friction", 0.0, limits::kMaxFriction, true, &BodyUncertainty::groundFriction};
        // An offset of up to a metre per axis.
        const Quantity kPosition{"position", -1.0, 1.0, false, &BodyUncertainty::position};
        const Quantity kHeading{"heading", -M_PI, M_PI, false, &BodyUncertainty::heading};
        const Quantity *const kQuantities[] = {&kMass, &kFriction, &kPosition, &kHeading};
        /// A relative spread's factors, and a relative standard deviation, stay below this.
        constexpr double kMaxFactor = 10.0;

        double finite(const nlohmann::json &v, const std::string &path)
        {
            if (!v.is_number() || !std::isfinite(v.get<double>()))
                throw sceneError(path, "expected a finite number");
            return v.get<double>();
        }

        const Quantity *findQuantity(const std::string &key)
        {
            for (const Quantity *q : kQuantities)
                if (key == q->key)
                    return q;
            return nullptr;
        }

        Spread readSpread(const JsonReader &parent, const Quantity &q)
        {
            Spread s;
            if (!parent.has(q.key))
                return s;
            const JsonReader r = parent.object(q.key);
            r.allowOnly({"uniform", "gaussian", "relative"});
            if (r.has("uniform") == r.has("gaussian"))
                throw sceneError(r.path(), "give one of \"uniform\": [low, high] or \"gaussian\": standard deviation");
            if (r.has("relative"))
            {
                const nlohmann::json &v = r.node()["relative"];
                if (!v.is_boolean())
                    throw sceneError(r.childPath("relative"), "expected true or false");
                s.relative = v.get<bool>();
            }
            if (r.has("uniform"))
            {
                const std::string path = r.childPath("uniform");
                const nlohmann::json &v = r.node()["uniform"];
                if (!v.is_array() || v.size() != 2)
                    throw sceneError(path, "expected [low, high]");
                s.kind = Spread::Kind::Uniform;
                s.low = finite(v[0], path + "[0]");
                s.high = finite(v[1], path + "[1]");
            }
            else
            {
                s.kind = Spread::Kind::Gaussian;
                s.low = finite(r.node()["gaussian"], r.childPath("gaussian"));
            }
            const SpreadProblem problem = spreadProblem(s, q.key);
            if (!problem.message.empty())
                throw sceneError(r.childPath(problem.field.c_str()), problem.message);
            return s;
        }

        Spread over(const Spread &base, const Spread &top)
        {
            return top.given() ? top : base;
        }
    }  // namespace

    SpreadProblem spreadProblem(const Spread &s, const std::string &quantity)
    {
        const Quantity *q = findQuantity(quantity);
        if (!q)
            return {"", "not a quantity with a spread"};
        if (s.relative && !q->mayBeRelative)
            return {"relative", "a pose's spread is an offset, in m or rad, never relative"};
        if (s.kind == Spread::Kind::Uniform)
        {
            if (s.low > s.high)
                return {"uniform", "low is above high"};
            if (s.relative && (!(s.low > 0.0) || s.high > kMaxFactor))
                return {"uniform", "factors of the nominal value must lie in (0, 10]"};
            if (!s.relative && (s.low < q->lowest || s.high > q->highest))
                return {"uniform", "must lie within [" + std::to_string(q->lowest) + ", " + std::to_string(q->highest) +
                                       "]" + (q->mayBeRelative ? " (or give factors with \"relative\": true)" : "")};
        }
        else if (s.kind == Spread::Kind::Gaussian)
        {
            const double most = s.relative ? kMaxFactor : q->highest - q->lowest;
            if (s.low < 0.0 || s.low > most)
                return {"gaussian", "a standard deviation in [0, " + std::to_string(most) + "]"};
        }
        return {};
    }

    BodyUncertainty readBodyUncertainty(const JsonReader &r)
    {
        r.allowOnly({kMass.key, kFriction.key, kPosition.key, kHeading.key});
        BodyUncertainty b;
        b.mass = readSpread(r, kMass);
        b.groundFriction = readSpread(r, kFriction);
        b.position = readSpread(r, kPosition);
        b.heading = readSpread(r, kHeading);
        return b;
    }

    BodyUncertainty overlay(const BodyUncertainty &base, const BodyUncertainty &top)
    {
        return {over(base.mass, top.mass), over(base.groundFriction, top.groundFriction),
                over(base.position, top.position), over(base.heading, top.heading)};
    }

    void applyUncertaintyBlock(const JsonReader &r, Scene &scene, bool overrideObjects)
    {
        r.allowOnly({"objects", "robot"});
        if (r.has("objects"))
        {
            const BodyUncertainty every = readBodyUncertainty(r.object("objects"));
            for (std::size_t i = 0; i < scene.movable.size(); ++i)
            {
                MovableObject &m = scene.movable[i];
                if (overrideObjects)
                {
                    m.uncertainty = overlay(m.uncertainty, every);
                    continue;
                }
                // Recorded, so that a spread the object's ontology individual states comes first.
                const std::string path = "movable[" + std::to_string(i) + "].uncertainty.";
                for (const Quantity *q : kQuantities)
                    if (!(m.uncertainty.*q->spread).given() && (every.*q->spread).given())
                        scene.sharedSpreads.insert(path + q->key);
                m.uncertainty = overlay(every, m.uncertainty);
            }
        }
        if (r.has("robot"))
            scene.robot.uncertainty =
                overlay(scene.robot.uncertainty, readBodyUncertainty(r.object("robot")));
    }

    void applyUncertaintyText(Scene &scene, const std::string &text)
    {
        nlohmann::json doc;
        try
        {
            doc = nlohmann::json::parse(text);
        }
        catch (const nlohmann::json::exception &e)
        {
            throw Error(KPMP_E_PARSE, std::string("uncertainty is not valid JSON: ") + e.what());
        }
        applyUncertaintyBlock(JsonReader(doc, "uncertainty"), scene, true);
    }
}  // namespace kpmp
