#pragma once
#include "robot/robot_kind.hpp"
#include "robot/robot_model.hpp"

namespace kpmp
{
    /// The disc needs nothing beyond what every robot has (its radius, mass,
    /// floor friction and drive resistance are common fields the ontology may give).
    struct DiscSpec : RobotSpec
    {
    };

    const RobotKind &discKind();

    /// The holonomic disc: one body, pushed by a planar force at its centre.
    /// Control: a direction and a normalised magnitude in the force range.
    class DiscRobot : public RobotModel
    {
    public:
        explicit DiscRobot(const Scene &scene);
        std::size_t bodyCount() const override
        {
            return 1;
        }
        std::size_t toolBody() const override
        {
            return 0;
        }
        const b2Shape &bodyShape(std::size_t) const override
        {
            return shape_;
        }
        bool bodyCollides(std::size_t) const override
        {
            return true;
        }
        void build(b2World &world, b2Body *ground, const WorldState &state, std::vector<b2Body *> &bodies) const override;
        void actuate(const std::vector<b2Body *> &bodies, const Actuation &a) const override;
        void addSubspaces(ompl::base::CompoundStateSpace &space, const Scene &scene) const override;
        unsigned subspaceCount() const override
        {
            return 2;
        }
        void read(const ompl::base::CompoundState *state, WorldState &out) const override;
        void write(const WorldState &in, ompl::base::CompoundState *state) const override;
        void start(WorldState &out) const override;
        void placeTool(WorldState &w, Vec2 p, double heading) const override;
        unsigned controlDimension() const override
        {
            return 2;
        }
        ompl::base::RealVectorBounds controlBounds() const override;
        void aim(const WorldState &state, double heading, double *u) const override;
        void setEffort(double effort, double *u) const override;
        bool rotates() const override
        {
            return false;  // a fixed-rotation body
        }
        Actuation actuation(const WorldState &state, const ControlRange &range, const double *u) const override;
        double stepPower(const WorldState &before, const WorldState &after, const Actuation &a, double dt) const override;
        const char *violatesLimits(const WorldState &w) const override;

    private:
        b2CircleShape shape_;
    };
}  // namespace kpmp
