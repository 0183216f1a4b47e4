// The public header is valid, warning-free C++17 on its own.
#include <kpmp/kpmp.h>

int main()
{
    kpmp_metrics m{};
    m.struct_size = sizeof m;
    return kpmp_version_number() == KPMP_VERSION_NUMBER && m.struct_size > 0 ? 0 : 1;
}
