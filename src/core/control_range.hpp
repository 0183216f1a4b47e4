#pragma once

namespace kpmp
{
    /// A range of force magnitude for the robot's tool, N: what the reasoning
    /// process computes (or plain mode fixes) and a robot turns into actuation.
    struct ControlRange
    {
        double min = 0.0, max = 0.0;
    };
}  // namespace kpmp
