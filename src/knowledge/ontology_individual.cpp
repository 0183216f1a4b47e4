#include "knowledge/ontology_individual.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace kpmp
{
    std::string ontologyNumber(double v)
    {
        std::ostringstream s;
        s.precision(12);
        s << v;
        return s.str();
    }

    std::string locate(const RdfTerm &t, const std::string &individual, const std::string &property)
    {
        return "ontology file '" + t.file + "' line " + std::to_string(t.line) + ": individual '" + individual +
               "' property kp:" + property;
    }

    std::string Individual::name() const
    {
        return Ontology::localName(iri_);
    }

    double Individual::number(const std::string &property) const
    {
        std::string where;
        const std::optional<RdfTerm> t = single(property, where);
        if (!t)
            return kUnset;
        static const std::set<std::string> numeric{
            vocab::kXsd + "double",  vocab::kXsd + "decimal", vocab::kXsd + "float",
            vocab::kXsd + "integer", vocab::kXsd + "int",     vocab::kXsd + "long",
            vocab::kXsd + "nonNegativeInteger", vocab::kXsd + "positiveInteger"};
        if (t->kind != RdfTerm::Literal || (!t->datatype.empty() && !numeric.count(t->datatype)))
            throw Error(KPMP_E_ONTOLOGY, where + ": expected a number (xsd:double), found " + describe(*t));
        errno = 0;
        char *end = nullptr;
        const double d = std::strtod(t->value.c_str(), &end);
        if (t->value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(d))
            throw Error(KPMP_E_ONTOLOGY, where + ": \"" + t->value + "\" is not a finite number");
        return d;
    }

    std::string Individual::link(const std::string &property) const
    {
        std::string where;
        const std::optional<RdfTerm> t = single(property, where);
        if (!t)
            return "";
        if (t->kind == RdfTerm::Literal)
            throw Error(KPMP_E_ONTOLOGY, where + ": expected an individual, found " + describe(*t));
        return t->value;
    }

    std::string Individual::text(const std::string &property) const
    {
        std::string where;
        const std::optional<RdfTerm> t = single(property, where);
        if (!t)
            return "";
        if (t->kind != RdfTerm::Literal || !(t->datatype.empty() || t->datatype == vocab::kXsd + "string"))
            throw Error(KPMP_E_ONTOLOGY, where + ": expected a string, found " + describe(*t));
        return t->value;
    }

    bool Individual::flag(const std::string &property, bool otherwise) const
    {
        std::string where;
        const std::optional<RdfTerm> t = single(property, where);
        if (!t)
            return otherwise;
        if (t->kind == RdfTerm::Literal && t->datatype == vocab::kXsd + "boolean")
        {
            if (t->value == "true" || t->value == "1")
                return true;
            if (t->value == "false" || t->value == "0")
                return false;
        }
        throw Error(KPMP_E_ONTOLOGY, where + ": expected true or false (xsd:boolean), found " + describe(*t));
    }

    bool Individual::has(const std::string &property) const
    {
        return !o_.values(iri_, vocab::kNs + property).empty();
    }

    bool Individual::isA(const std::string &cls) const
    {
        return o_.isA(iri_, vocab::kNs + cls);
    }

    std::string Individual::where(const std::string &property) const
    {
        const std::vector<RdfTerm> v = o_.values(iri_, vocab::kNs + property);
        return v.empty() ? "ontology individual '" + name() + "' property kp:" + property
                         : locate(v[0], name(), property);
    }

    std::optional<RdfTerm> Individual::single(const std::string &property, std::string &where) const
    {
        const std::vector<RdfTerm> v = o_.values(iri_, vocab::kNs + property);
        where = v.empty() ? "ontology individual '" + name() + "' property kp:" + property
                          : locate(v[0], name(), property);
        if (v.size() > 1)
            throw Error(KPMP_E_ONTOLOGY, where + ": has " + std::to_string(v.size()) + " values, expected one");
        return v.empty() ? std::nullopt : std::optional<RdfTerm>(v[0]);
    }

    std::string Individual::describe(const RdfTerm &t)
    {
        if (t.kind != RdfTerm::Literal)
            return "<" + t.value + ">";
        return "\"" + t.value + "\"" + (t.datatype.empty() ? "" : "^^<" + t.datatype + ">");
    }
}  // namespace kpmp
