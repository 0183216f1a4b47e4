#pragma once
#include "scene/scene.hpp"

namespace kpmp
{
    /// Completes a parsed scene from its ontology (scene.ontologyPath), one
    /// source of truth per value: a value both give must agree, a value
    /// neither gives is an error naming the individual and the property, and
    /// every object individual must be a body of the scene. Scenes without an
    /// ontology are left as they are. Throws kpmp::Error.
    void completeFromOntology(Scene &scene);

    class Ontology;
    /// The same with an ontology already read.
    void completeFromOntology(Scene &scene, const Ontology &ontology);
}  // namespace kpmp
