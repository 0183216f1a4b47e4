#pragma once
// Reading an ontology individual's properties for the merge into a scene:
// each value read by its kind (number, link, string, flag), one value per
// property, and every error naming the file, line, individual and property.
#include <optional>
#include <string>

#include "knowledge/ontology.hpp"
#include "scene/scene.hpp"

namespace kpmp
{
    /// A number as messages print it (12 significant digits).
    std::string ontologyNumber(double v);
    /// "ontology file 'f' line n: individual 'x' property kp:p": where a statement stands.
    std::string locate(const RdfTerm &t, const std::string &individual, const std::string &property);

    /// Reads data properties of one individual, naming it in every error.
    class Individual
    {
    public:
        Individual(const Ontology &o, std::string iri) : o_(o), iri_(std::move(iri))
        {
        }
        std::string name() const;
        /// The number `property` gives, or kUnset when absent.
        double number(const std::string &property) const;
        /// The single IRI `property` links to, or "".
        std::string link(const std::string &property) const;
        /// The plain string `property` gives, or "" when absent.
        std::string text(const std::string &property) const;
        /// The boolean `property` gives (xsd:boolean, `true` in Turtle), or `otherwise` when absent.
        bool flag(const std::string &property, bool otherwise) const;
        bool has(const std::string &property) const;
        bool isA(const std::string &cls) const;
        /// Where `property`'s value stands: file, line, individual and property.
        std::string where(const std::string &property) const;

    private:
        /// The one value of `property` (none when absent; more than one is an
        /// error); `where` names the individual and property for messages.
        std::optional<RdfTerm> single(const std::string &property, std::string &where) const;
        static std::string describe(const RdfTerm &t);
        const Ontology &o_;
        std::string iri_;
    };
}  // namespace kpmp
