/* The public header is valid, warning-free C11 on its own. */
#include <kpmp/kpmp.h>

int main(void)
{
    kpmp_planner_def def;
    kpmp_planner_def_default(&def);
    return def.struct_size == sizeof def && kpmp_abi_version() == KPMP_ABI_VERSION ? 0 : 1;
}
