#pragma once
// A hook a thread may set to be called before each propagation step it
// simulates: a sliced query (session/slice_gate.hpp) pauses there in the work
// after its search (replays, the full-world judge, shortcutting), which has no
// termination condition of OMPL's to pause at. Unset, it costs a test per step.
namespace kpmp
{
    class StepHook
    {
    public:
        virtual ~StepHook() = default;
        virtual void beforeStep() = 0;
    };

    /// The calling thread's hook (null: none).
    StepHook *&stepHook();
}  // namespace kpmp
