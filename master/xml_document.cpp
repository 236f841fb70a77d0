#include "master/xml_document.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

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

// The schema at `xsd_path`, compiled once per path (the schemas are the project's own files).
xmlSchemaPtr cached_schema(const std::string& xsd_path) {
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
    return entry.schema;
}

// load_xml's textual DOCTYPE/ENTITY check, reading the file in chunks instead of whole; counts
// `count_tag` on the way (0 if null).
std::size_t refuse_declarations(const std::string& path, const std::string& display, const char* count_tag) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(display + ": cannot open file");
    static const char* const decls[] = {"<!DOCTYPE", "<!ENTITY"};
    long found[2] = {0, 0};  // line of the first occurrence, 0 = none
    const std::string tag = count_tag ? count_tag : "";
    // A string split across two chunks is found in the next window, which starts with the last
    // `keep` bytes of this one; an occurrence ending inside those was counted already.
    const std::size_t keep = std::max<std::size_t>(8, tag.size());
    std::size_t count = 0;
    std::vector<char> chunk(1 << 16);
    std::string window;
    std::size_t carried = 0;
    long line = 1;  // line at the start of `window`
    bool any = false;
    while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) || in.gcount() > 0) {
        any = true;
        window.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
        for (int d = 0; d < 2; ++d) {
            auto pos = found[d] ? std::string::npos : window.find(decls[d]);
            if (pos != std::string::npos)
                found[d] = line + std::count(window.begin(), window.begin() + static_cast<long>(pos), '\n');
        }
        if (!tag.empty())
            for (auto pos = window.find(tag); pos != std::string::npos; pos = window.find(tag, pos + 1))
                if (pos + tag.size() > carried) ++count;
        const std::size_t drop = window.size() > keep ? window.size() - keep : 0;
        line += std::count(window.begin(), window.begin() + static_cast<long>(drop), '\n');
        window.erase(0, drop);
        carried = window.size();
    }
    if (!any) throw InputError(display + ": empty file, expected XML");
    for (int d = 0; d < 2; ++d)
        if (found[d])
            throw InputError(display + ": line " + std::to_string(found[d]) + ": " + (decls[d] + 2) +
                             " declaration not allowed (no DTDs or entities in untrusted XML)");
    return count;
}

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
    xmlSchemaValidCtxtPtr vctxt = xmlSchemaNewValidCtxt(cached_schema(xsd_path));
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

// Parser errors are collected through libxml2's global structured handler, as in load_xml (with
// xmlTextReaderSetStructuredErrorHandler they did not arrive once the schema was plugged in,
// libxml2 2.9.14); the schema validator reports to its own context's handler (constructor).
struct XmlStream::Collect {
    explicit Collect(XmlStream* s) { xmlSetStructuredErrorFunc(s, XmlStream::on_error); }
    ~Collect() { xmlSetStructuredErrorFunc(nullptr, nullptr); }
};

XmlStream::XmlStream(const std::string& path, const std::string& xsd_path, const std::string& display,
                     const char* count_tag)
    : display_(display), xsd_name_(xsd_path.substr(xsd_path.find_last_of('/') + 1)) {
    tag_count_ = refuse_declarations(path, display, count_tag);
    xmlSchemaPtr schema = xsd_path.empty() ? nullptr : cached_schema(xsd_path);
    saved_loader_ = xmlGetExternalEntityLoader();
    xmlSetExternalEntityLoader(refuse_external);
    // The options of load_xml: no entity expansion, no DTD loading, no network, errors collected.
    {
        Collect c(this);  // the reader reads the first bytes (encoding) now
        reader_ = xmlReaderForFile(path.c_str(), nullptr,
                                   XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_NOCDATA);
    }
    if (reader_ && schema) {
        vctxt_ = xmlSchemaNewValidCtxt(schema);
        if (vctxt_) xmlSchemaSetValidStructuredErrors(vctxt_, on_error, this);
        if (!vctxt_ || xmlTextReaderSchemaValidateCtxt(reader_, vctxt_, 0) != 0) {
            release();
            throw InputError(display + ": out of memory creating schema validator");
        }
    }
    if (!reader_) {
        release();
        throw InputError(display + ": out of memory creating XML reader");
    }
}

XmlStream::~XmlStream() { release(); }

void XmlStream::release() {
    if (reader_) xmlFreeTextReader(reader_);  // unplugs the validator first
    if (vctxt_) xmlSchemaFreeValidCtxt(vctxt_);
    reader_ = nullptr;
    vctxt_ = nullptr;
    if (saved_loader_) xmlSetExternalEntityLoader(saved_loader_);
    saved_loader_ = nullptr;
}

void XmlStream::on_error(void* self, xmlErrorPtr err) {
    if (err == nullptr || err->level == XML_ERR_WARNING) return;
    auto* s = static_cast<XmlStream*>(self);
    Error& e = err->domain == XML_FROM_SCHEMASV ? s->schema_error_ : s->xml_error_;
    if (e.set) return;
    e.set = true;
    e.line = err->line;
    e.message = err->message ? err->message : (&e == &s->xml_error_ ? "unknown XML error" : "validation failed");
    while (!e.message.empty() && (e.message.back() == '\n' || e.message.back() == ' ')) e.message.pop_back();
}

void XmlStream::throw_xml_error() const {
    if (doctype_)
        throw InputError(display_ + ": DOCTYPE declaration not allowed (no DTDs or entities in untrusted XML)");
    throw InputError(display_ + ": line " + std::to_string(xml_error_.line) + ": invalid XML: " +
                     (xml_error_.set ? xml_error_.message : std::string("not well-formed XML")));
}

bool XmlStream::advance(bool skip_subtree) {
    if (at_end_) return false;
    if (failed_) throw_xml_error();
    int rc;
    {
        Collect c(this);
        rc = skip_subtree ? xmlTextReaderNext(reader_) : xmlTextReaderRead(reader_);
    }
    if (rc == 1 && xmlTextReaderNodeType(reader_) == XML_READER_TYPE_DOCUMENT_TYPE) doctype_ = true;
    if (rc < 0 || xml_error_.set || doctype_) {
        failed_ = true;
        throw_xml_error();
    }
    if (rc == 0) {
        at_end_ = true;
        return false;
    }
    return true;
}

bool XmlStream::read() { return advance(false); }
bool XmlStream::skip() { return advance(true); }

bool XmlStream::at_element() const {
    return !at_end_ && xmlTextReaderNodeType(reader_) == XML_READER_TYPE_ELEMENT;
}
int XmlStream::depth() const { return at_end_ ? -1 : xmlTextReaderDepth(reader_); }
const xmlNode* XmlStream::node() const { return at_end_ ? nullptr : xmlTextReaderCurrentNode(reader_); }

const xmlNode* XmlStream::expand() {
    const xmlNode* n;
    {
        Collect c(this);
        n = xmlTextReaderExpand(reader_);
    }
    if (!n || xml_error_.set) {
        failed_ = true;
        throw_xml_error();
    }
    return n;
}

bool XmlStream::first_child() {
    const int d = depth();
    if (xmlTextReaderIsEmptyElement(reader_) == 1) return false;
    while (read()) {
        if (depth() <= d) return false;  // the element's end tag
        if (depth() == d + 1 && at_element()) return true;
    }
    return false;
}

bool XmlStream::next_sibling(int parent_depth) {
    bool more = skip();
    while (more) {
        if (depth() <= parent_depth) return false;  // the parent's end tag
        if (depth() == parent_depth + 1 && at_element()) return true;
        more = read();
    }
    return false;
}

void XmlStream::finish() {
    while (read()) {
    }
    if (schema_error_.set || (vctxt_ && xmlTextReaderIsValid(reader_) != 1))
        throw InputError(display_ + ": line " + std::to_string(schema_error_.line) + ": not valid against " +
                         xsd_name_ + ": " + (schema_error_.set ? schema_error_.message : std::string("validation failed")));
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
