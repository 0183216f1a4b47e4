#pragma once
// Typed, path-aware access to a JSON scene document: every failure names the
// field by its JSON path ("movable[2].shape.width") and says what is wrong.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geometry.hpp"

namespace kpmp
{
    class JsonReader
    {
    public:
        JsonReader(const nlohmann::json &node, std::string path) : node_(node), path_(std::move(path))
        {
        }

        const std::string &path() const
        {
            return path_;
        }
        const nlohmann::json &node() const
        {
            return node_;
        }
        bool has(const char *key) const;
        /// Rejects keys not in `allowed`, so a misspelt field is not silently ignored.
        void allowOnly(std::initializer_list<const char *> allowed) const;
        void allowOnly(const std::vector<const char *> &allowed) const;

        JsonReader object(const char *key) const;  ///< a required object member
        JsonReader element(std::size_t index) const;
        std::size_t arraySize(const char *key, std::size_t minCount, std::size_t maxCount) const;
        JsonReader array(const char *key) const;

        double number(const char *key) const;
        double number(const char *key, double fallback) const;
        /// A number that must lie in [lo, hi].
        double number(const char *key, double lo, double hi) const;
        double number(const char *key, double lo, double hi, double fallback) const;
        std::int64_t integer(const char *key, std::int64_t lo, std::int64_t hi) const;
        std::int64_t integer(const char *key, std::int64_t lo, std::int64_t hi, std::int64_t fallback) const;
        std::string string(const char *key) const;
        std::string string(const char *key, const std::string &fallback) const;
        /// One of `choices`.
        std::string choice(const char *key, std::initializer_list<const char *> choices,
                           const std::string &fallback) const;
        Vec2 vec2(const char *key) const;
        Pose pose(const char *key) const;  ///< [x, y] or [x, y, theta]
        /// An optional velocity: [vx, vy] (m/s), with `angular` [vx, vy] or [vx, vy, w] (rad/s); at rest if absent.
        Twist velocity(const char *key, bool angular) const;

        std::string childPath(const char *key) const
        {
            return path_.empty() ? std::string(key) : path_ + "." + key;
        }

    private:
        const nlohmann::json &member(const char *key) const;
        double checkedNumber(const nlohmann::json &value, const std::string &path) const;

        const nlohmann::json &node_;
        std::string path_;
    };
}  // namespace kpmp
