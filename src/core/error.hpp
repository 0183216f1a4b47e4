#pragma once
// The one exception type the core throws. The C ABI turns it into a status
// code and the thread's last-error message; nothing else crosses that line.
#include <stdexcept>
#include <string>

#include "kpmp/kpmp.h"

namespace kpmp
{
    class Error : public std::runtime_error
    {
    public:
        Error(kpmp_status status, const std::string &message) : std::runtime_error(message), status_(status)
        {
        }
        kpmp_status status() const
        {
            return status_;
        }

    private:
        kpmp_status status_;
    };

    /// A scene field is wrong: `path` is its JSON path, such as "movable[1].mass".
    inline Error sceneError(const std::string &path, const std::string &why)
    {
        return Error(KPMP_E_SCENE, path + ": " + why);
    }
}  // namespace kpmp
