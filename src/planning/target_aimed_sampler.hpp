#pragma once
// RRT, EST, PDST and SyclopRRT grow their trees towards target states they
// choose, asking DirectedControlSampler::sampleTo for a control from a tree
// state towards the target. OMPL's default draws one control at random and
// ignores the target. In kappa mode the knowledge knows how the robot moves
// (RobotModel::aim: the disc and the arm's end effector push along a
// heading, the car drives and steers towards it), so a share of those
// controls head for the target's tool position instead: the planner's own
// Voronoi bias, made to work through the robot's kinematics. The share is
// `reasoning.target_share` of the controls that the knowledge did not aim
// already (selector at or above steer_share); the rest stay uniform, so every
// planner stays probabilistically complete. The force magnitude still comes
// from the reasoning's range. KPIECE1, SyclopEST and SST give no target and
// are unaffected; plain modes keep OMPL's default sampler.
#include <ompl/control/ControlSampler.h>
#include <ompl/control/DirectedControlSampler.h>

namespace kpmp
{
    class Problem;

    class TargetAimedControlSampler : public ompl::control::DirectedControlSampler
    {
    public:
        TargetAimedControlSampler(const ompl::control::SpaceInformation *si, const Problem &problem);

        unsigned int sampleTo(ompl::control::Control *control, const ompl::base::State *source,
                              ompl::base::State *dest) override;
        unsigned int sampleTo(ompl::control::Control *control, const ompl::control::Control *previous,
                              const ompl::base::State *source, ompl::base::State *dest) override;

    private:
        /// Draws a control (after `previous` when given), aims it at `dest` when
        /// its selector falls in the target band, and propagates it from
        /// `source` for a sampled number of steps while valid into `dest`.
        unsigned int sample(ompl::control::Control *control, const ompl::control::Control *previous,
                            const ompl::base::State *source, ompl::base::State *dest);

        const Problem &problem_;
        ompl::control::ControlSamplerPtr controls_;
    };
}  // namespace kpmp
