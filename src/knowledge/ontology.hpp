#pragma once
// Semantic knowledge K_S: an OWL 2 ontology in Turtle, read with serd (a
// conforming RDF parser) into triples, with the RDFS subclass closure the
// classification needs. Local owl:imports are followed.
#include <map>
#include <set>
#include <string>
#include <vector>

namespace kpmp
{
    /// IRIs of the kpmp vocabulary (scenes/ontology/kpmp.ttl).
    namespace vocab
    {
        inline const std::string kNs = "urn:kpmp:ontology#";
        inline const std::string kRdfType = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
        inline const std::string kSubClassOf = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
        inline const std::string kImports = "http://www.w3.org/2002/07/owl#imports";
        inline const std::string kXsd = "http://www.w3.org/2001/XMLSchema#";
    }  // namespace vocab

    struct RdfTerm
    {
        enum Kind
        {
            Iri,
            Blank,
            Literal
        } kind = Iri;
        std::string value;     ///< IRI, blank label or lexical form
        std::string datatype;  ///< literals: datatype IRI ("" for plain strings)
        std::string file;      ///< the ontology file the statement is in
        unsigned line = 0;     ///< the line the statement ends on (where its object is)
    };

    class Ontology
    {
    public:
        /// Reads `path` and every local file it owl:imports. Throws kpmp::Error:
        /// KPMP_E_IO, or KPMP_E_PARSE with file, line and column.
        static Ontology load(const std::string &path);
        /// Reads Turtle text; `name` is used in messages and as the base IRI.
        void readTurtle(const std::string &text, const std::string &name);

        /// Individuals (subjects with an rdf:type), by IRI.
        std::vector<std::string> individuals() const;
        /// Is `individual` an instance of `classIri`, directly or through rdfs:subClassOf?
        bool isA(const std::string &individual, const std::string &classIri) const;
        /// Values of `predicate` on `subject`.
        std::vector<RdfTerm> values(const std::string &subject, const std::string &predicate) const;
        /// Every statement, in no particular order.
        template <class F>
        void forEachStatement(F f) const
        {
            for (const auto &[subject, preds] : triples_)
                for (const auto &[predicate, objects] : preds)
                    for (const RdfTerm &o : objects)
                        f(subject, predicate, o);
        }
        const std::vector<std::string> &files() const
        {
            return files_;
        }

        /// The part of an IRI after '#' (or the last '/').
        static std::string localName(const std::string &iri);

    private:
        friend struct SerdHandler;
        void add(const std::string &s, const std::string &p, const RdfTerm &o);
        bool subclassOf(const std::string &cls, const std::string &ancestor, std::set<std::string> &seen) const;

        std::map<std::string, std::map<std::string, std::vector<RdfTerm>>> triples_;
        std::vector<std::string> files_;
    };
}  // namespace kpmp
