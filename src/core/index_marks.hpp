#pragma once
// Values over indices (a scene's objects) that are clear between uses and are cleared where they
// were set: among a thousand objects a propagation marks a handful, and clearing every entry would
// cost more than the propagation's own work. A use begins with reset(); every write goes through
// set(), which lists the entry before writing it, so a use cut short by an exception leaves
// nothing the next reset() does not clear.
#include <cstddef>
#include <vector>

namespace kpmp
{
    template <typename T>
    class IndexMarks
    {
    public:
        /// `clear`: the value of an entry no use has set.
        explicit IndexMarks(T clear = T{}) : clear_(clear) {}

        /// `n` entries, every one clear: only those set since the last reset are cleared, unless
        /// the count changed.
        void reset(std::size_t n)
        {
            if (values_.size() != n)
            {
                values_.assign(n, clear_);
                marked_.clear();
                return;
            }
            for (std::size_t i : marked_)
                values_[i] = clear_;
            marked_.clear();
        }

        void set(std::size_t i, T value)
        {
            if (values_[i] == clear_ && value != clear_)
                marked_.push_back(i);  // first: a throwing push_back leaves the entry clear
            values_[i] = value;
        }

        const T &operator[](std::size_t i) const
        {
            return values_[i];
        }
        std::size_t size() const
        {
            return values_.size();
        }
        /// The entries set since the last reset, in the order first set (some may be clear again).
        const std::vector<std::size_t> &marked() const
        {
            return marked_;
        }
        /// The values alone, as a whole (what two uses set compares equal when the values do).
        bool operator==(const IndexMarks &other) const
        {
            return values_ == other.values_;
        }
        bool operator!=(const IndexMarks &other) const
        {
            return !(*this == other);
        }

    private:
        T clear_;
        std::vector<T> values_;
        std::vector<std::size_t> marked_;
    };
}  // namespace kpmp
