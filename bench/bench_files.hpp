#pragma once
// What the benchmark programs share in reading their inputs.
#include <fstream>
#include <iterator>
#include <string>

namespace bench
{
    /// A file's whole text into `out`; false when it cannot be opened (the bench says so and stops).
    inline bool readTextFile(const char *path, std::string &out)
    {
        std::ifstream in(path);
        if (!in)
            return false;
        out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        return true;
    }
}  // namespace bench
