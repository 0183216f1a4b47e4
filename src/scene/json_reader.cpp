#include "scene/json_reader.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "core/error.hpp"
#include "core/spelling.hpp"

namespace kpmp
{
    namespace
    {
        std::string typeName(const nlohmann::json &v)
        {
            return v.type_name();
        }

        std::string formatNumber(double v)
        {
            std::ostringstream s;
            s << v;
            return s.str();
        }
    }  // namespace

    bool JsonReader::has(const char *key) const
    {
        return node_.is_object() && node_.contains(key);
    }

    void JsonReader::allowOnly(std::initializer_list<const char *> allowed) const
    {
        allowOnly(std::vector<const char *>(allowed));
    }

    void JsonReader::allowOnly(const std::vector<const char *> &allowed) const
    {
        if (!node_.is_object())
            throw sceneError(path_.empty() ? "(document)" : path_, "expected an object, found " + typeName(node_));
        for (auto it = node_.begin(); it != node_.end(); ++it)
        {
            bool known = false;
            for (const char *k : allowed)
                known = known || it.key() == k;
            if (known)
                continue;
            const std::string nearest = nearestName(it.key(), std::vector<std::string>(allowed.begin(), allowed.end()), true);
            throw sceneError(childPath(it.key().c_str()),
                             "unknown field" + (nearest.empty() ? std::string() : " (did you mean \"" + nearest + "\"?)"));
        }
    }

    const nlohmann::json &JsonReader::member(const char *key) const
    {
        if (!node_.is_object())
            throw sceneError(path_.empty() ? "(document)" : path_, "expected an object, found " + typeName(node_));
        auto it = node_.find(key);
        if (it == node_.end())
            throw sceneError(childPath(key), "missing");
        return *it;
    }

    JsonReader JsonReader::object(const char *key) const
    {
        const nlohmann::json &v = member(key);
        if (!v.is_object())
            throw sceneError(childPath(key), "expected an object, found " + typeName(v));
        return JsonReader(v, childPath(key));
    }

    JsonReader JsonReader::array(const char *key) const
    {
        const nlohmann::json &v = member(key);
        if (!v.is_array())
            throw sceneError(childPath(key), "expected an array, found " + typeName(v));
        return JsonReader(v, childPath(key));
    }

    std::size_t JsonReader::arraySize(const char *key, std::size_t minCount, std::size_t maxCount) const
    {
        const JsonReader a = array(key);
        const std::size_t n = a.node_.size();
        if (n < minCount || n > maxCount)
            throw sceneError(a.path_, "expected " + std::to_string(minCount) + " to " + std::to_string(maxCount) +
                                          " elements, found " + std::to_string(n));
        return n;
    }

    JsonReader JsonReader::element(std::size_t index) const
    {
        return JsonReader(node_.at(index), path_ + "[" + std::to_string(index) + "]");
    }

    double JsonReader::checkedNumber(const nlohmann::json &value, const std::string &path) const
    {
        if (!value.is_number())
            throw sceneError(path, "expected a number, found " + typeName(value));
        const double v = value.get<double>();
        if (!std::isfinite(v))
            throw sceneError(path, "must be finite");
        return v;
    }

    double JsonReader::number(const char *key) const
    {
        return checkedNumber(member(key), childPath(key));
    }

    double JsonReader::number(const char *key, double fallback) const
    {
        return has(key) ? number(key) : fallback;
    }

    double JsonReader::number(const char *key, double lo, double hi) const
    {
        const double v = number(key);
        if (v < lo || v > hi)
            throw sceneError(childPath(key), "must be in [" + formatNumber(lo) + ", " + formatNumber(hi) +
                                                 "], found " + formatNumber(v));
        return v;
    }

    double JsonReader::number(const char *key, double lo, double hi, double fallback) const
    {
        return has(key) ? number(key, lo, hi) : fallback;
    }

    std::int64_t JsonReader::integer(const char *key, std::int64_t lo, std::int64_t hi) const
    {
        const nlohmann::json &v = member(key);
        const double d = checkedNumber(v, childPath(key));
        if (!v.is_number_integer() && std::floor(d) != d)
            throw sceneError(childPath(key), "expected a whole number, found " + formatNumber(d));
        if (d < static_cast<double>(lo) || d > static_cast<double>(hi))
            throw sceneError(childPath(key), "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                                                 "], found " + formatNumber(d));
        return static_cast<std::int64_t>(d);
    }

    std::int64_t JsonReader::integer(const char *key, std::int64_t lo, std::int64_t hi, std::int64_t fallback) const
    {
        return has(key) ? integer(key, lo, hi) : fallback;
    }

    std::string JsonReader::string(const char *key) const
    {
        const nlohmann::json &v = member(key);
        if (!v.is_string())
            throw sceneError(childPath(key), "expected a string, found " + typeName(v));
        std::string s = v.get<std::string>();
        if (s.size() > 4096)
            throw sceneError(childPath(key), "longer than 4096 characters");
        if (s.find('\0') != std::string::npos)
            throw sceneError(childPath(key), "contains a NUL character");
        return s;
    }

    std::string JsonReader::string(const char *key, const std::string &fallback) const
    {
        return has(key) ? string(key) : fallback;
    }

    std::string JsonReader::choice(const char *key, std::initializer_list<const char *> choices,
                                   const std::string &fallback) const
    {
        const std::string s = string(key, fallback);
        std::string list;
        for (const char *c : choices)
        {
            if (s == c)
                return s;
            list += list.empty() ? std::string("\"") + c + "\"" : std::string(", \"") + c + "\"";
        }
        throw sceneError(childPath(key), "\"" + s + "\" is not one of " + list);
    }

    Vec2 JsonReader::vec2(const char *key) const
    {
        arraySize(key, 2, 2);
        const JsonReader a = array(key);
        return {checkedNumber(a.node_[0], a.path_ + "[0]"), checkedNumber(a.node_[1], a.path_ + "[1]")};
    }

    Pose JsonReader::pose(const char *key) const
    {
        arraySize(key, 2, 3);
        const JsonReader a = array(key);
        Pose p;
        p.x = checkedNumber(a.node_[0], a.path_ + "[0]");
        p.y = checkedNumber(a.node_[1], a.path_ + "[1]");
        if (a.node_.size() == 3)
        {
            p.theta = checkedNumber(a.node_[2], a.path_ + "[2]");
            if (std::fabs(p.theta) > 1000.0)
                throw sceneError(a.path_ + "[2]", "heading beyond +-1000 rad");
            p.theta = userHeading(p.theta);
        }
        return p;
    }

    Twist JsonReader::velocity(const char *key, bool angular) const
    {
        Twist v;
        if (!has(key))
            return v;
        arraySize(key, 2, angular ? 3 : 2);
        const JsonReader a = array(key);
        double *out[3] = {&v.vx, &v.vy, &v.w};
        for (std::size_t i = 0; i < a.node_.size(); ++i)
        {
            const std::string at = a.path_ + "[" + std::to_string(i) + "]";
            *out[i] = checkedNumber(a.node_[i], at);
            if (std::fabs(*out[i]) > 1000.0)
                throw sceneError(at, "beyond +-1000");
        }
        return v;
    }
}  // namespace kpmp
