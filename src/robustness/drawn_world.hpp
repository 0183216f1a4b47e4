#pragma once
// One world drawn from a scene's uncertainty (scene/uncertainty.hpp): every
// mass, floor friction and start pose the scene spreads drawn once, the start
// then settled at rest in full physics as a load settles a scene's (so a drawn
// pose that puts a box into a wall's skin is where Box2D would leave it). The
// draw depends on the seed, the sample number and the body only: sample k of a
// seed is the same world whether 10 or 1000 are drawn, and a spread added to
// one body leaves every other body's draws as they were.
#include <cstdint>
#include <memory>

#include "loading/settle_start.hpp"
#include "physics/world_state.hpp"
#include "planning/robust_worlds.hpp"
#include "scene/scene.hpp"
#include "world/scene_geometry.hpp"

namespace kpmp
{
    struct DrawnWorld
    {
        Scene scene;  ///< the nominal scene with the drawn values in it
        std::unique_ptr<SceneGeometry> geometry;  ///< built from `scene`: its robot model reads the drawn mass
        WorldState start;                         ///< at rest (unless the scene starts in motion)
        SettleReport settled;

        DrawnWorld() = default;
        DrawnWorld(const DrawnWorld &) = delete;  // `geometry` refers to `scene`
        DrawnWorld &operator=(const DrawnWorld &) = delete;
    };

    /// Draws the scene's spreads into `scene` (its poses are the start's before settling).
    /// `strata` 0: each world's draws independent (a check's fresh worlds); n > 0: world `sample`
    /// of n worlds stratified, each quantity of each body a Latin hypercube over them (every
    /// n-quantile of its distribution taken by one world: a few worlds still span it, as robust
    /// planning's do). A Gaussian mass or friction is truncated to the quantity's range.
    void drawScene(Scene &scene, std::uint32_t seed, std::uint64_t sample, std::size_t strata = 0);

    /// World `sample` of `seed` drawn from `nominal`, its start settled. Throws KPMP_E_SCENE
    /// naming the object when the drawn start never comes to rest.
    std::unique_ptr<DrawnWorld> drawWorld(const Scene &nominal, std::uint32_t seed, std::uint64_t sample,
                                          std::size_t strata = 0);

    /// `world` as a robust search and a plan's judge play it (it must outlive the result).
    ParticleWorld particleWorld(const DrawnWorld &world);
}  // namespace kpmp
