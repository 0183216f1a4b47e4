// The vocabulary check of an ontology before its merge: every kp: property a
// statement uses and every kp: class an individual is typed with or derived
// from is one the loaded ontologies declare, or the error names the nearest.
#include "knowledge/vocabulary_check.hpp"

#include <set>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/spelling.hpp"
#include "knowledge/ontology_individual.hpp"

namespace kpmp
{
    namespace
    {
        const std::string &ns()
        {
            return vocab::kNs;
        }

        /// " (did you mean kp:X?)" for the vocabulary IRI of `iris` nearest to local name `name`, or "".
        std::string didYouMean(const std::string &name, const std::set<std::string> &iris)
        {
            std::vector<std::string> names;
            for (const std::string &k : iris)
                names.push_back(Ontology::localName(k));
            const std::string nearest = nearestName(name, names, false);
            return nearest.empty() ? std::string() : " (did you mean kp:" + nearest + "?)";
        }
    }  // namespace

    /// Every kp: property a statement uses must be one the vocabulary declares
    /// (an owl:DatatypeProperty or owl:ObjectProperty of the loaded ontologies,
    /// scenes/ontology/kpmp.ttl among them): a misspelt one would silently give
    /// nothing, as an unknown scene field would, and a scene field is an error.
    void checkVocabulary(const Ontology &o)
    {
        const std::string owl = "http://www.w3.org/2002/07/owl#";
        std::set<std::string> known;
        for (const std::string &iri : o.individuals())
            for (const RdfTerm &t : o.values(iri, vocab::kRdfType))
                if (iri.compare(0, ns().size(), ns()) == 0 &&
                    (t.value == owl + "DatatypeProperty" || t.value == owl + "ObjectProperty"))
                    known.insert(iri);
        // Every kp: class an individual is typed with is one the vocabulary declares too (an
        // unknown one would leave the individual out, and the message name it missing).
        std::set<std::string> classes;
        for (const std::string &iri : o.individuals())
            for (const RdfTerm &t : o.values(iri, vocab::kRdfType))
                if (iri.compare(0, ns().size(), ns()) == 0 && t.value == owl + "Class")
                    classes.insert(iri);
        for (const std::string &iri : o.individuals())
            for (const RdfTerm &t : o.values(iri, vocab::kRdfType))
                if (t.value.compare(0, ns().size(), ns()) == 0 && !classes.count(t.value))
                {
                    throw Error(KPMP_E_ONTOLOGY,
                                "ontology file '" + t.file + "' line " + std::to_string(t.line) + ": individual '" +
                                    Ontology::localName(iri) + "' is of class kp:" + Ontology::localName(t.value) +
                                    ", which is not a class of kpmp's vocabulary" +
                                    didYouMean(Ontology::localName(t.value), classes));
                }
        const std::string subClassOf = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
        o.forEachStatement([&](const std::string &subject, const std::string &predicate, const RdfTerm &t) {
            if (predicate != subClassOf || t.value.compare(0, ns().size(), ns()) != 0 || classes.count(t.value))
                return;
            throw Error(KPMP_E_ONTOLOGY, "ontology file '" + t.file + "' line " + std::to_string(t.line) +
                                             ": class '" + Ontology::localName(subject) + "' is a subclass of kp:" +
                                             Ontology::localName(t.value) +
                                             ", which is not a class of kpmp's vocabulary" +
                                             didYouMean(Ontology::localName(t.value), classes));
        });
        o.forEachStatement([&](const std::string &subject, const std::string &predicate, const RdfTerm &t) {
            if (predicate.compare(0, ns().size(), ns()) != 0 || known.count(predicate))
                return;
            const std::string name = Ontology::localName(predicate);
            throw Error(KPMP_E_ONTOLOGY, locate(t, Ontology::localName(subject), name) +
                                             ": not a property of kpmp's vocabulary" + didYouMean(name, known));
        });
    }
}  // namespace kpmp
