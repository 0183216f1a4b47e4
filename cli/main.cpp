// kpmp: plan, inspect and benchmark kappa-PMP scenes from the command line.
// Uses only the public C header, as any program embedding libkpmp would.
#include <cstdio>
#include <string>
#include <vector>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "cli_common.hpp"

using namespace cli;

int main(int argc, char **argv)
{
#ifdef __GLIBC__
    // Every propagation builds a fresh Box2D world and frees it whole; by default glibc hands the
    // freed top of the heap back to the kernel each time and the next world faults it in again
    // (among 100 bodies a fifth of the planning time). A host's choice, so the host makes it
    // (docs/architecture.md, "One propagation step").
    mallopt(M_TRIM_THRESHOLD, 64 << 20);
#endif
    if (kpmp_version_number() != KPMP_VERSION_NUMBER)
        std::fprintf(stderr, "kpmp: warning: built against libkpmp %d but running %s\n", KPMP_VERSION_NUMBER,
                     kpmp_version_string());
    if (argc < 2)
        return usageError("no command given");
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    if (command == "--help" || command == "-h" || command == "help")
    {
        if (!args.empty() && printUsage(args[0]))
            return 0;
        printUsage("");
        return 0;
    }
    setCommand(command);
    for (const std::string &a : args)
        if (a == "--help" || a == "-h")
        {
            if (printUsage(command))
                return 0;
            return usageError("unknown command " + command);
        }
    if (command == "plan")
        return planCommand(args);
    if (command == "knowledge")
        return knowledgeCommand(args);
    if (command == "bench")
        return benchCommand(args);
    if (command == "render")
        return renderCommand(args);
    if (command == "planners")
        return plannersCommand(args);
    if (command == "generate")
        return generateCommand(args);
    if (command == "replay")
        return replayCommand(args);
    if (command == "robustness")
        return robustnessCommand(args);
    if (command == "version")
    {
        std::printf("kpmp %s (ABI %d)\n", kpmp_version_string(), kpmp_abi_version());
        return 0;
    }
    setCommand("");
    return usageError("unknown command " + command);
}
