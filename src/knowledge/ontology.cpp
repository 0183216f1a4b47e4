#include "knowledge/ontology.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <serd/serd.h>

#include "core/error.hpp"

namespace kpmp
{
    namespace
    {
        constexpr std::size_t kMaxOntologyBytes = 16u << 20;
        constexpr int kMaxImportDepth = 8;
        constexpr int kMaxNesting = 256;

        /// serd reads nested blank nodes and collections recursively: refuse
        /// nesting deep enough to exhaust the host's stack, before serd sees it.
        /// Brackets inside strings, IRIs and comments do not count.
        int nestingDepth(const std::string &t)
        {
            int depth = 0, worst = 0;
            for (std::size_t i = 0; i < t.size(); ++i)
            {
                const char c = t[i];
                if (c == '#')
                    i = std::min(t.find('\n', i), t.size());
                else if (c == '<')
                    i = std::min(t.find('>', i), t.size());
                else if (c == '"' || c == '\'')
                {
                    // Long strings ("""...""") and short ones; a backslash escapes.
                    const bool lng = t.compare(i, 3, std::string(3, c)) == 0;
                    const std::string end = lng ? std::string(3, c) : std::string(1, c);
                    std::size_t j = i + end.size();
                    while (j < t.size() && t.compare(j, end.size(), end) != 0)
                        j += t[j] == '\\' ? 2 : 1;
                    i = std::min(j + end.size() - 1, t.size());
                }
                else if (c == '[' || c == '(')
                    worst = std::max(worst, ++depth);
                else if ((c == ']' || c == ')') && depth > 0)
                    --depth;
            }
            return worst;
        }

        std::string readFile(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw Error(KPMP_E_IO, "cannot open ontology file '" + path + "'");
            std::ostringstream s;
            s << in.rdbuf();
            if (in.bad())
                throw Error(KPMP_E_IO, "cannot read ontology file '" + path + "'");
            if (s.str().size() > kMaxOntologyBytes)
                throw Error(KPMP_E_ONTOLOGY, "ontology file '" + path + "' is larger than 16 MiB");
            return s.str();
        }

        std::string directoryOf(const std::string &path)
        {
            const std::size_t slash = path.find_last_of('/');
            return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
        }

        /// Local file an owl:imports IRI names, or "" when it is not a local file.
        std::string importPath(const std::string &iri, const std::string &fromFile)
        {
            const std::string fileScheme = "file://";
            if (iri.compare(0, fileScheme.size(), fileScheme) == 0)
                return iri.substr(fileScheme.size());
            if (iri.find(':') != std::string::npos)
                return "";  // another scheme: not ours to fetch (no network access)
            return iri[0] == '/' ? iri : directoryOf(fromFile) + "/" + iri;
        }
    }  // namespace

    /// Collects serd's callbacks into an Ontology.
    struct SerdHandler
    {
        Ontology *ontology;
        SerdEnv *env;
        std::string name;
        std::string error;
        std::vector<std::string> imports;
        // The text serd reads a byte at a time, so the line it is on is known at each statement.
        const std::string *text = nullptr;
        std::size_t at = 0;
        unsigned line = 1;

        static size_t read(void *buf, size_t, size_t n, void *stream)
        {
            auto *self = static_cast<SerdHandler *>(stream);
            size_t k = 0;
            for (; k < n && self->at < self->text->size(); ++k)
            {
                const char c = (*self->text)[self->at++];
                static_cast<char *>(buf)[k] = c;
                // A newline counts once the byte after it is read: serd reads one
                // byte past a term, and that byte is often the line's end.
                if (self->at >= 2 && (*self->text)[self->at - 2] == '\n')
                    ++self->line;
            }
            return k;
        }
        static int streamError(void *)
        {
            return 0;
        }

        std::string expand(const SerdNode *node)
        {
            SerdNode full = serd_env_expand_node(env, node);
            if (!full.buf)
                return std::string(reinterpret_cast<const char *>(node->buf), node->n_bytes);
            std::string s(reinterpret_cast<const char *>(full.buf), full.n_bytes);
            serd_node_free(&full);
            return s;
        }

        RdfTerm term(const SerdNode *node, const SerdNode *datatype)
        {
            RdfTerm t;
            switch (node->type)
            {
                case SERD_LITERAL:
                    t.kind = RdfTerm::Literal;
                    t.value.assign(reinterpret_cast<const char *>(node->buf), node->n_bytes);
                    if (datatype)
                        t.datatype = expand(datatype);
                    break;
                case SERD_BLANK:
                    t.kind = RdfTerm::Blank;
                    t.value = "_:" + std::string(reinterpret_cast<const char *>(node->buf), node->n_bytes);
                    break;
                default:
                    t.kind = RdfTerm::Iri;
                    t.value = expand(node);
                    break;
            }
            return t;
        }

        static SerdStatus onBase(void *h, const SerdNode *uri)
        {
            return serd_env_set_base_uri(static_cast<SerdHandler *>(h)->env, uri);
        }
        static SerdStatus onPrefix(void *h, const SerdNode *name, const SerdNode *uri)
        {
            return serd_env_set_prefix(static_cast<SerdHandler *>(h)->env, name, uri);
        }
        static SerdStatus onStatement(void *h, SerdStatementFlags, const SerdNode *, const SerdNode *s,
                                      const SerdNode *p, const SerdNode *o, const SerdNode *datatype,
                                      const SerdNode *)
        {
            auto *self = static_cast<SerdHandler *>(h);
            const RdfTerm subject = self->term(s, nullptr);
            const std::string predicate = self->expand(p);
            RdfTerm object = self->term(o, datatype);
            object.file = self->name;
            object.line = self->line;
            if (predicate == vocab::kImports && object.kind == RdfTerm::Iri)
                self->imports.push_back(object.value);
            self->ontology->add(subject.value, predicate, object);
            return SERD_SUCCESS;
        }
        static SerdStatus onError(void *h, const SerdError *e)
        {
            auto *self = static_cast<SerdHandler *>(h);
            if (!self->error.empty())
                return SERD_SUCCESS;  // the first error is the one that explains
            char text[512];
            va_list args;
            va_copy(args, *e->args);
            std::vsnprintf(text, sizeof text, e->fmt, args);
            va_end(args);
            std::string msg(text);
            while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
                msg.pop_back();
            self->error = self->name + ":" + std::to_string(e->line) + ":" + std::to_string(e->col) + ": " + msg;
            return SERD_SUCCESS;
        }
    };

    void Ontology::add(const std::string &s, const std::string &p, const RdfTerm &o)
    {
        triples_[s][p].push_back(o);
    }

    void Ontology::readTurtle(const std::string &text, const std::string &name)
    {
        if (text.find('\0') != std::string::npos)
            throw Error(KPMP_E_PARSE, name + ": contains a NUL byte (not Turtle text)");
        if (nestingDepth(text) > kMaxNesting)
            throw Error(KPMP_E_PARSE, name + ": blank nodes or collections nested deeper than " +
                                          std::to_string(kMaxNesting));
        // A file IRI as base makes relative IRIs (<#x>, <other.ttl>, <../other.ttl>)
        // well defined. It must be absolute: "file://" + "scenes/x.ttl" would make
        // "scenes" the IRI's host, and a "../" import would resolve against the wrong path.
        std::error_code ec;
        const std::filesystem::path absolute = std::filesystem::absolute(name, ec).lexically_normal();
        const std::string baseIri = "file://" + (ec ? name : absolute.generic_string());
        SerdNode base = serd_node_from_string(SERD_URI, reinterpret_cast<const uint8_t *>(baseIri.c_str()));
        SerdHandler handler{this, serd_env_new(&base), name, "", {}, &text};
        SerdReader *reader = serd_reader_new(SERD_TURTLE, &handler, nullptr, &SerdHandler::onBase,
                                             &SerdHandler::onPrefix, &SerdHandler::onStatement, nullptr);
        serd_reader_set_strict(reader, true);
        // Blank node labels are the file's own: two files' "_:b1" (or two anonymous [ ... ]) are
        // different nodes.
        const std::string blankPrefix = "f" + std::to_string(files_.size()) + "_";
        serd_reader_add_blank_prefix(reader, reinterpret_cast<const uint8_t *>(blankPrefix.c_str()));
        serd_reader_set_error_sink(reader, &SerdHandler::onError, &handler);
        const SerdStatus st = serd_reader_read_source(reader, &SerdHandler::read, &SerdHandler::streamError, &handler,
                                                      reinterpret_cast<const uint8_t *>(name.c_str()), 1);
        serd_reader_free(reader);
        serd_env_free(handler.env);
        if (!handler.error.empty())
            throw Error(KPMP_E_PARSE, "ontology is not valid Turtle: " + handler.error);
        if (st != SERD_SUCCESS && st != SERD_FAILURE)
            throw Error(KPMP_E_PARSE, "ontology is not valid Turtle: " + name + ": " +
                                          reinterpret_cast<const char *>(serd_strerror(st)));
        files_.push_back(name);
        for (const std::string &iri : handler.imports)
        {
            const std::string path = importPath(iri, name);
            if (path.empty())
                continue;
            bool seen = false;
            for (const std::string &f : files_)
                seen = seen || f == path;
            if (seen)
                continue;
            if (files_.size() > static_cast<std::size_t>(kMaxImportDepth) * 4)
                throw Error(KPMP_E_ONTOLOGY, name + ": too many owl:imports");
            readTurtle(readFile(path), path);
        }
    }

    Ontology Ontology::load(const std::string &path)
    {
        Ontology o;
        o.readTurtle(readFile(path), path);
        return o;
    }

    std::vector<std::string> Ontology::individuals() const
    {
        std::vector<std::string> out;
        for (const auto &[subject, preds] : triples_)
            if (preds.count(vocab::kRdfType))
                out.push_back(subject);
        return out;
    }

    bool Ontology::subclassOf(const std::string &cls, const std::string &ancestor, std::set<std::string> &seen) const
    {
        if (cls == ancestor)
            return true;
        if (!seen.insert(cls).second)
            return false;  // a subclass cycle: already explored
        for (const RdfTerm &super : values(cls, vocab::kSubClassOf))
            if (super.kind == RdfTerm::Iri && subclassOf(super.value, ancestor, seen))
                return true;
        return false;
    }

    bool Ontology::isA(const std::string &individual, const std::string &classIri) const
    {
        for (const RdfTerm &t : values(individual, vocab::kRdfType))
        {
            std::set<std::string> seen;
            if (t.kind == RdfTerm::Iri && subclassOf(t.value, classIri, seen))
                return true;
        }
        return false;
    }

    std::vector<RdfTerm> Ontology::values(const std::string &subject, const std::string &predicate) const
    {
        const auto s = triples_.find(subject);
        if (s == triples_.end())
            return {};
        const auto p = s->second.find(predicate);
        return p == s->second.end() ? std::vector<RdfTerm>{} : p->second;
    }

    std::string Ontology::localName(const std::string &iri)
    {
        const std::size_t at = iri.find_last_of("#/");
        return at == std::string::npos ? iri : iri.substr(at + 1);
    }
}  // namespace kpmp
