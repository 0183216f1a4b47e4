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
// are unaffected; plain modes aim nothing.
//
// With the planner parameter `directed_samples` k above 1 (both modes) it tries
// k controls from the tree state and keeps the one whose end lies nearest the
// target (as OMPL's SimpleDirectedControlSampler with k does), preferring any
// that ran the planner's least duration over one that did not (the planner
// drops those). With k = 1 a plain mode keeps OMPL's own sampler.
#include <ompl/control/ControlSampler.h>
#include <ompl/control/DirectedControlSampler.h>

namespace kpmp
{
    class Problem;

    class TargetAimedControlSampler : public ompl::control::DirectedControlSampler
    {
    public:
        /// `candidates`: k, at least 1 (Problem::setDirectedSamples clamps it). `aims`: kappa mode (a plain mode's controls stay as drawn).
        TargetAimedControlSampler(const ompl::control::SpaceInformation *si, const Problem &problem,
                                  unsigned candidates, bool aims);
        ~TargetAimedControlSampler() override;

        unsigned int sampleTo(ompl::control::Control *control, const ompl::base::State *source,
                              ompl::base::State *dest) override;
        unsigned int sampleTo(ompl::control::Control *control, const ompl::control::Control *previous,
                              const ompl::base::State *source, ompl::base::State *dest) override;

    private:
        /// The best of k candidates (bestOf), from `source` towards the target `dest` holds; the
        /// end reached into `dest`.
        unsigned int bestOf(ompl::control::Control *control, const ompl::control::Control *previous,
                            const ompl::base::State *source, ompl::base::State *dest);
        /// Draws a control (after `previous` when given), aims it at `target` when its selector
        /// falls in the target band, and propagates it from `source` for a sampled number of
        /// steps while valid into `end`.
        unsigned int candidate(ompl::control::Control *control, const ompl::control::Control *previous,
                               const ompl::base::State *source, const ompl::base::State *target,
                               ompl::base::State *end);

        const Problem &problem_;
        ompl::control::ControlSamplerPtr controls_;
        const unsigned candidates_;
        const bool aims_;
        ompl::base::State *target_ = nullptr, *tryEnd_ = nullptr;  ///< k > 1: the target, a candidate's end
        ompl::control::Control *tryControl_ = nullptr;             ///< k > 1: a candidate's control
    };
}  // namespace kpmp
