#include "master/ssp_reader.hpp"

#include <cstring>
#include <filesystem>
#include <set>

#include <libxml/tree.h>

#include "master/fmu_loader.hpp"
#include "master/lexical.hpp"
#include "master/model_description.hpp"
#include "master/xml_document.hpp"

namespace rotorsim::master {
namespace {

namespace fs = std::filesystem;

// The project's own annotation for what SSP 1.0 cannot express (the communication step);
// the type is the placeholder used by the shared example (ssp-facts.md section 13).
constexpr const char* kRotorsimAnnotationType = "org.example.rotorsim";
constexpr const char* kRotorsimNs = "urn:example:rotorsim:ssp";

std::string str(const xmlChar* s) { return s ? reinterpret_cast<const char*>(s) : ""; }

struct Reader {
    std::string file;
    std::string base_dir;  // folder of the .ssd: relative URIs resolve against it
    std::string confine;   // lexical prefix every resolved path must keep ("" = none)
    mutable std::vector<std::string> parameter_files;  // .ssv files read, in order

    [[noreturn]] void fail(const xmlNode* n, const std::string& element, const std::string& what) const {
        throw InputError(file + ": " + element + (n ? " (" + xml_where(n) + ")" : "") + ": " + what);
    }

    std::vector<const xmlNode*> kids(const xmlNode* p, const char* ns = nullptr, const char* name = nullptr) const {
        std::vector<const xmlNode*> out;
        for (const xmlNode* c = p ? p->children : nullptr; c; c = c->next) {
            if (c->type != XML_ELEMENT_NODE) continue;
            if (name && !xml_is(c, name, ns)) continue;
            out.push_back(c);
        }
        return out;
    }
    const xmlNode* kid(const xmlNode* p, const char* ns, const char* name) const {
        auto v = kids(p, ns, name);
        return v.empty() ? nullptr : v.front();
    }

    std::optional<double> dbl(const xmlNode* n, const char* attr, const std::string& element) const {
        std::string v;
        if (!xml_attr(n, attr, v)) return std::nullopt;
        auto d = parse_xs_double(v);
        if (!d) fail(n, element, std::string(attr) + "=\"" + v + "\" is not a number");
        return d;
    }

    // A relative URI reference -> a path below base_dir. Only relative references are
    // supported (ssp-facts.md section 4); inside an .ssp the result must stay in the archive.
    std::string resolve(const xmlNode* n, const std::string& element, const std::string& uri) const {
        if (uri.empty()) fail(n, element, "empty source (components without an implementation are not supported)");
        if (uri.find('#') != std::string::npos)
            fail(n, element, "source \"" + uri + "\": fragment references (#...) are not supported");
        auto colon = uri.find(':');
        if (colon != std::string::npos && uri.find('/') > colon)
            fail(n, element, "source \"" + uri + "\": only relative URIs are supported");
        if (uri.front() == '/') fail(n, element, "source \"" + uri + "\": only relative URIs are supported");
        std::string decoded;
        for (std::size_t i = 0; i < uri.size(); ++i) {
            if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
                std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
                decoded += static_cast<char>(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
                i += 2;
            } else {
                decoded += uri[i];
            }
        }
        if (decoded.find('\0') != std::string::npos) fail(n, element, "source \"" + uri + "\": NUL in path");
        fs::path p = (fs::path(base_dir) / decoded).lexically_normal();
        if (!confine.empty()) {
            auto rel = p.lexically_relative(fs::path(confine).lexically_normal());
            if (rel.empty() || *rel.begin() == "..")
                fail(n, element, "source \"" + uri + "\": leaves the .ssp archive");
        }
        return p.string();
    }

    std::vector<SspParameter> read_parameter_set(const xmlNode* set, const std::string& set_file,
                                                 const std::string& prefix) const {
        std::vector<SspParameter> out;
        if (!xml_is(set, "ParameterSet", kSsvNs))
            throw InputError(set_file + ": <" + str(set->name) + "> (" + xml_where(set) +
                             "): not an SSP 1.0 parameter set (root must be ssv:ParameterSet in namespace " + kSsvNs +
                             ")");
        std::string version = xml_attr_or(set, "version", "");
        if (version != "1.0")
            throw InputError(set_file + ": ParameterSet (" + xml_where(set) + "): version \"" + version +
                             "\" is not supported (SSP 1.0)");
        std::set<std::string> units;
        if (const xmlNode* u = kid(set, kSsvNs, "Units"))
            for (const xmlNode* unit : kids(u, kSscNs, "Unit")) units.insert(xml_attr_or(unit, "name", ""));
        std::set<std::string> names;
        const xmlNode* params = kid(set, kSsvNs, "Parameters");
        for (const xmlNode* p : kids(params, kSsvNs, "Parameter")) {
            SspParameter sp;
            std::string local = xml_attr_or(p, "name", "");
            sp.where = set_file + ": Parameter \"" + local + "\" (" + xml_where(p) + ")";
            if (!names.insert(local).second)
                throw InputError(sp.where + ": duplicate parameter name in the set");
            sp.name = prefix + local;
            for (const xmlNode* v : kids(p, kSsvNs)) {
                std::string t = str(v->name);
                if (t == "Annotations") continue;
                if (t == "Enumeration" || t == "Binary")
                    throw InputError(sp.where + ": ssv:" + t + " values are not supported");
                sp.type = t;
                sp.value = xml_attr_or(v, "value", "");
                sp.unit = xml_attr_or(v, "unit", "");
                if (!sp.unit.empty() && !units.count(sp.unit))
                    throw InputError(sp.where + ": unit \"" + sp.unit + "\" is not defined in this file's ssv:Units");
            }
            if (sp.type.empty()) throw InputError(sp.where + ": no value element");
            out.push_back(std::move(sp));
        }
        return out;
    }

    // ssd:ParameterBindings of a component or system; values in document order (later wins).
    std::vector<SspParameter> read_bindings(const xmlNode* owner, const std::string& owner_name) const {
        std::vector<SspParameter> out;
        const xmlNode* pbs = kid(owner, kSsdNs, "ParameterBindings");
        for (const xmlNode* pb : kids(pbs, kSsdNs, "ParameterBinding")) {
            const std::string element = "ParameterBinding of \"" + owner_name + "\"";
            std::string type = xml_attr_or(pb, "type", "application/x-ssp-parameter-set");
            if (type != "application/x-ssp-parameter-set")
                fail(pb, element, "type \"" + type + "\" is not supported (only application/x-ssp-parameter-set)");
            if (xml_attr_or(pb, "sourceBase", "SSD") != "SSD")
                fail(pb, element, "sourceBase=\"component\" is not supported");
            if (kid(pb, kSsdNs, "ParameterMapping")) fail(pb, element, "ParameterMapping is not supported");
            std::string prefix = xml_attr_or(pb, "prefix", "");
            std::string source;
            bool has_source = xml_attr(pb, "source", source);
            const xmlNode* inline_values = kid(pb, kSsdNs, "ParameterValues");
            if (has_source && inline_values) fail(pb, element, "has both source and inline ParameterValues");
            if (has_source) {
                std::string path = resolve(pb, element, source);
                parameter_files.push_back(path);
                std::string display = file + ": " + source;
                XmlDocPtr doc = load_xml(path, display);
                const xmlNode* root = xmlDocGetRootElement(doc.get());
                if (!xml_is(root, "ParameterSet", kSsvNs)) read_parameter_set(root, display, prefix);  // throws
                validate_xml(doc.get(), schema_dir() + "/ssp1/SystemStructureParameterValues.xsd", display);
                auto v = read_parameter_set(root, display, prefix);
                out.insert(out.end(), v.begin(), v.end());
            } else if (inline_values) {
                auto sets = kids(inline_values);
                if (sets.size() != 1) fail(inline_values, element, "ParameterValues must hold exactly one ssv:ParameterSet");
                // The SSD schema checks inline sets only laxly: validate a copy against the SSV schema.
                XmlDocPtr copy(xmlNewDoc(reinterpret_cast<const xmlChar*>("1.0")));
                xmlNode* node = xmlDocCopyNode(const_cast<xmlNode*>(sets[0]), copy.get(), 1);
                if (!node) fail(sets[0], element, "cannot copy the inline parameter set");
                xmlDocSetRootElement(copy.get(), node);
                std::string display = file + ": inline ParameterSet (" + xml_where(sets[0]) + ")";
                if (!xml_is(node, "ParameterSet", kSsvNs)) read_parameter_set(node, display, prefix);  // throws
                validate_xml(copy.get(), schema_dir() + "/ssp1/SystemStructureParameterValues.xsd", display);
                auto v = read_parameter_set(sets[0], file, prefix);
                out.insert(out.end(), v.begin(), v.end());
            } else {
                fail(pb, element, "neither source nor inline ParameterValues");
            }
        }
        return out;
    }

    std::vector<SspConnector> read_connectors(const xmlNode* owner, const std::string& owner_name) const {
        std::vector<SspConnector> out;
        std::set<std::string> names;
        for (const xmlNode* c : kids(kid(owner, kSsdNs, "Connectors"), kSsdNs, "Connector")) {
            SspConnector sc;
            sc.name = xml_attr_or(c, "name", "");
            sc.kind = xml_attr_or(c, "kind", "");
            sc.line = static_cast<int>(xmlGetLineNo(c));
            if (!names.insert(sc.name).second)
                fail(c, "Connector \"" + owner_name + "." + sc.name + "\"", "duplicate connector name");
            for (const xmlNode* t : kids(c, kSscNs)) {
                sc.type = str(t->name);
                if (sc.type == "Real") sc.unit = xml_attr_or(t, "unit", "");
            }
            out.push_back(std::move(sc));
        }
        return out;
    }
};

}  // namespace

SspSystem read_ssd(const std::string& path, const std::string& display, const std::string& confine_dir) {
    Reader r;
    r.file = display;
    r.base_dir = fs::path(path).parent_path().string();
    if (r.base_dir.empty()) r.base_dir = ".";
    r.confine = confine_dir;
    XmlDocPtr doc = load_xml(path, display);
    const xmlNode* root = xmlDocGetRootElement(doc.get());
    if (!xml_is(root, "SystemStructureDescription", kSsdNs))
        r.fail(root, "<" + str(root->name) + ">",
               std::string("not an SSP 1.x system structure (root must be SystemStructureDescription in namespace ") +
                   kSsdNs + ")");
    std::string version = xml_attr_or(root, "version", "");
    if (version != "1.0")
        r.fail(root, "SystemStructureDescription", "version \"" + version + "\" is not supported (SSP 1.0)");
    validate_xml(doc.get(), schema_dir() + "/ssp1/SystemStructureDescription.xsd", display);

    SspSystem sys;
    sys.file = display;
    sys.name = xml_attr_or(root, "name", "");
    const xmlNode* system = r.kid(root, kSsdNs, "System");
    sys.system_name = xml_attr_or(system, "name", "");
    sys.connectors = r.read_connectors(system, sys.system_name);
    sys.parameters = r.read_bindings(system, sys.system_name);
    if (r.kid(system, kSsdNs, "SignalDictionaries"))
        r.fail(r.kid(system, kSsdNs, "SignalDictionaries"), "SignalDictionaries", "signal dictionaries are not supported");

    std::set<std::string> element_names;
    for (const xmlNode* e : r.kids(r.kid(system, kSsdNs, "Elements"))) {
        std::string en = xml_attr_or(e, "name", "");
        if (!xml_is(e, "Component", kSsdNs))
            r.fail(e, std::string("ssd:") + str(e->name) + " \"" + en + "\"",
                   "nested systems and signal dictionary references are not supported");
        const std::string element = "Component \"" + en + "\"";
        if (!element_names.insert(en).second) r.fail(e, element, "duplicate element name");
        std::string type = xml_attr_or(e, "type", "application/x-fmu-sharedlibrary");
        if (type == "application/x-ssp-definition" || type == "application/x-ssp-package")
            r.fail(e, element, "nested SSD/SSP components are not supported");
        if (type != "application/x-fmu-sharedlibrary") r.fail(e, element, "unknown component type \"" + type + "\"");
        std::string impl = xml_attr_or(e, "implementation", "any");
        if (impl != "any" && impl != "CoSimulation")
            r.fail(e, element, "implementation \"" + impl + "\" is not supported (co-simulation only)");
        SspComponent c;
        c.name = en;
        c.line = static_cast<int>(xmlGetLineNo(e));
        c.source = xml_attr_or(e, "source", "");
        c.path = r.resolve(e, element, c.source);
        c.connectors = r.read_connectors(e, en);
        c.parameters = r.read_bindings(e, en);
        sys.components.push_back(std::move(c));
    }
    sys.parameter_files = r.parameter_files;
    if (sys.components.empty()) r.fail(system, "System \"" + sys.system_name + "\"", "no components");

    for (const xmlNode* cn : r.kids(r.kid(system, kSsdNs, "Connections"), kSsdNs, "Connection")) {
        SspConnection c;
        c.start_element = xml_attr_or(cn, "startElement", "");
        c.start_connector = xml_attr_or(cn, "startConnector", "");
        c.end_element = xml_attr_or(cn, "endElement", "");
        c.end_connector = xml_attr_or(cn, "endConnector", "");
        c.line = static_cast<int>(xmlGetLineNo(cn));
        for (const xmlNode* t : r.kids(cn, kSscNs)) {
            std::string tn = str(t->name);
            if (tn == "LinearTransformation") {
                c.linear = true;
                c.factor = r.dbl(t, "factor", "LinearTransformation").value_or(1.0);
                c.offset = r.dbl(t, "offset", "LinearTransformation").value_or(0.0);
            } else {
                r.fail(t, "Connection", "ssc:" + tn + " is not supported");
            }
        }
        if (xml_attr_or(cn, "suppressUnitConversion", "false") == "true" ||
            xml_attr_or(cn, "suppressUnitConversion", "false") == "1") {
            // Nothing to suppress: this master never converts units (different units are refused).
        }
        sys.connections.push_back(std::move(c));
    }

    if (const xmlNode* de = r.kid(root, kSsdNs, "DefaultExperiment")) {
        sys.start = r.dbl(de, "startTime", "DefaultExperiment");
        sys.stop = r.dbl(de, "stopTime", "DefaultExperiment");
        for (const xmlNode* a : r.kids(r.kid(de, kSsdNs, "Annotations"), kSscNs, "Annotation")) {
            if (xml_attr_or(a, "type", "") != kRotorsimAnnotationType) continue;  // others' annotations: skip
            for (const xmlNode* s : r.kids(a, kRotorsimNs, "Stepping")) sys.step = r.dbl(s, "stepSize", "Stepping");
        }
    }
    return sys;
}

}  // namespace rotorsim::master
