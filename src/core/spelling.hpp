#pragma once
// The name a user most likely meant, for "did you mean ...?" in error messages: the scene
// reader's unknown fields and the ontology's unknown properties and classes ask it.
#include <algorithm>
#include <string>
#include <vector>

namespace kpmp
{
    /// Levenshtein distance: insertions, deletions and substitutions.
    inline std::size_t editDistance(const std::string &a, const std::string &b)
    {
        std::vector<std::size_t> row(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j)
            row[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i)
        {
            std::size_t diagonal = row[0];
            row[0] = i;
            for (std::size_t j = 1; j <= b.size(); ++j)
            {
                const std::size_t up = row[j];
                row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
                diagonal = up;
            }
        }
        return row[b.size()];
    }

    /// Of `known`, the one nearest to `name` by edit distance; "" when `known` is empty. With
    /// `closeOnly`, only one that is close: within a third of the name's length (at least 2),
    /// or sharing its first three letters (`position` for `pose`).
    inline std::string nearestName(const std::string &name, const std::vector<std::string> &known, bool closeOnly)
    {
        std::string nearest;
        std::size_t best = static_cast<std::size_t>(-1);
        for (const std::string &k : known)
        {
            std::size_t d = editDistance(name, k);
            const bool samePrefix = name.size() >= 3 && k.size() >= 3 && name.compare(0, 3, k, 0, 3) == 0;
            if (closeOnly && !samePrefix && d > std::max<std::size_t>(2, name.size() / 3))
                continue;
            if (samePrefix)
                d = std::min<std::size_t>(d, 2);
            if (d < best)
            {
                best = d;
                nearest = k;
            }
        }
        return nearest;
    }
}  // namespace kpmp
