#pragma once
namespace kpmp
{
    class Ontology;
    /// Every kp: property a statement uses must be one the vocabulary declares (an
    /// owl:DatatypeProperty or owl:ObjectProperty of the loaded ontologies,
    /// scenes/ontology/kpmp.ttl among them), and every kp: class an individual is typed
    /// with or a class is derived from one it declares as an owl:Class: a misspelt one
    /// would silently give nothing, as an unknown scene field would, and a scene field is
    /// an error. Throws kpmp::Error (KPMP_E_ONTOLOGY) naming the file, the line and the
    /// nearest declared name.
    void checkVocabulary(const Ontology &o);
}  // namespace kpmp
