#include "master/xml_document.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <libxml/parser.h>
#include <libxml/xmlerror.h>
#include <libxml/xmlschemas.h>

#include "master/model_description.hpp"

namespace rotorsim::master {
namespace {

// Collects the first libxml2 error; later ones are usually consequences of the first.
struct FirstError {
    bool set = false;
    int line = 0;
    std::string message;
};

void collect_error(void* user, xmlErrorPtr err) {
    auto* fe = static_cast<FirstError*>(user);
    if (fe->set || err == nullptr || err->level == XML_ERR_WARNING) return;
    fe->set = true;
    fe->line = err->line;
    fe->message = err->message ? err->message : "unknown XML error";
    while (!fe->message.empty() && (fe->message.back() == '\n' || fe->message.back() == ' '))
        fe->message.pop_back();
}

// Returning no input makes libxml2 report "failed to load external entity" and stop.
xmlParserInputPtr refuse_external(const char*, const char*, xmlParserCtxtPtr) { return nullptr; }

// RAII: swap libxml2's global external entity loader for one that loads nothing.
struct NoExternalLoads {
    xmlExternalEntityLoader saved;
    NoExternalLoads() : saved(xmlGetExternalEntityLoader()) { xmlSetExternalEntityLoader(refuse_external); }
    ~NoExternalLoads() { xmlSetExternalEntityLoader(saved); }
};

struct ParserCtxtFree {
    void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

struct SchemaEntry {
    xmlSchemaPtr schema = nullptr;
    ~SchemaEntry() {
        if (schema) xmlSchemaFree(schema);
    }
};

}  // namespace

XmlDocPtr load_xml(const std::string& path, const std::string& display) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(display + ": cannot open file");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.empty()) throw InputError(display + ": empty file, expected XML");
    // The cheap textual check gives a clear message; the loader below is the hard guarantee.
    for (const char* decl : {"<!DOCTYPE", "<!ENTITY"}) {
        auto pos = text.find(decl);
        if (pos != std::string::npos) {
            int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
            throw InputError(display + ": line " + std::to_string(line) + ": " + (decl + 2) +
                             " declaration not allowed (no DTDs or entities in untrusted XML)");
        }
    }
    std::unique_ptr<xmlParserCtxt, ParserCtxtFree> ctxt(xmlNewParserCtxt());
    if (!ctxt) throw InputError(display + ": out of memory creating XML parser");
    FirstError fe;
    xmlSetStructuredErrorFunc(&fe, collect_error);
    NoExternalLoads guard;
    // No XML_PARSE_NOENT (entities stay unexpanded), no DTDLOAD/DTDATTR, NONET; errors are
    // collected above instead of printed.
    xmlDoc* doc = xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()), path.c_str(), nullptr,
                                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_NOCDATA);
    xmlSetStructuredErrorFunc(nullptr, nullptr);
    XmlDocPtr owned(doc);
    if (!doc || fe.set || !ctxt->wellFormed) {
        std::string msg = fe.set ? fe.message : "not well-formed XML";
        throw InputError(display + ": line " + std::to_string(fe.line) + ": invalid XML: " + msg);
    }
    if (doc->intSubset || doc->extSubset)
        throw InputError(display + ": DOCTYPE declaration not allowed (no DTDs or entities in untrusted XML)");
    if (!xmlDocGetRootElement(doc)) throw InputError(display + ": no root element");
    return owned;
}

void validate_xml(xmlDoc* doc, const std::string& xsd_path, const std::string& display) {
    static std::map<std::string, SchemaEntry> cache;
    auto& entry = cache[xsd_path];
    if (!entry.schema) {
        FirstError fe;
        xmlSchemaParserCtxtPtr pctxt = xmlSchemaNewParserCtxt(xsd_path.c_str());
        if (!pctxt) throw InputError(xsd_path + ": cannot read schema");
        xmlSchemaSetParserStructuredErrors(pctxt, collect_error, &fe);
        entry.schema = xmlSchemaParse(pctxt);
        xmlSchemaFreeParserCtxt(pctxt);
        if (!entry.schema)
            throw InputError(xsd_path + ": line " + std::to_string(fe.line) + ": cannot compile schema: " +
                             (fe.set ? fe.message : std::string("unknown error")));
    }
    xmlSchemaValidCtxtPtr vctxt = xmlSchemaNewValidCtxt(entry.schema);
    if (!vctxt) throw InputError(display + ": out of memory creating schema validator");
    FirstError fe;
    xmlSchemaSetValidStructuredErrors(vctxt, collect_error, &fe);
    int rc = xmlSchemaValidateDoc(vctxt, doc);
    xmlSchemaFreeValidCtxt(vctxt);
    if (rc != 0) {
        throw InputError(display + ": line " + std::to_string(fe.line) + ": not valid against " +
                         xsd_path.substr(xsd_path.find_last_of('/') + 1) + ": " +
                         (fe.set ? fe.message : std::string("validation failed")));
    }
}

bool xml_attr(const xmlNode* node, const char* name, std::string& out) {
    xmlChar* v = xmlGetNoNsProp(node, reinterpret_cast<const xmlChar*>(name));
    if (!v) return false;
    out = reinterpret_cast<const char*>(v);
    xmlFree(v);
    return true;
}

std::string xml_attr_or(const xmlNode* node, const char* name, const std::string& fallback) {
    std::string v;
    return xml_attr(node, name, v) ? v : fallback;
}

bool xml_is(const xmlNode* node, const char* local_name, const char* ns_href) {
    if (!node || node->type != XML_ELEMENT_NODE) return false;
    if (std::strcmp(reinterpret_cast<const char*>(node->name), local_name) != 0) return false;
    if (ns_href == nullptr) return node->ns == nullptr;
    return node->ns && node->ns->href && std::strcmp(reinterpret_cast<const char*>(node->ns->href), ns_href) == 0;
}

std::string xml_where(const xmlNode* node) { return "line " + std::to_string(xmlGetLineNo(node)); }

}  // namespace rotorsim::master
