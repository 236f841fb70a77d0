#pragma once
// Loading untrusted XML (modelDescription.xml, .ssd, .ssv) safely with libxml2, and validating it
// against the standard's XSD. Shared by the modelDescription parser and the SSP reader so both
// get the same guarantees: no network, no DTD, no entity expansion, first error with its line.
#include <memory>
#include <string>

#include <libxml/tree.h>
#include <libxml/xmlreader.h>
#include <libxml/xmlschemas.h>

namespace rotorsim::master {

struct XmlDocFree {
    void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
using XmlDocPtr = std::unique_ptr<xmlDoc, XmlDocFree>;

// Parses `path`. Any DOCTYPE/ENTITY declaration is refused before libxml2 sees the text (an FMU
// or scenario is untrusted input and has no business declaring entities), every external load is
// refused while parsing, and the document must be well-formed. `display` names the file in
// messages (e.g. "Foo.fmu: modelDescription.xml", not the temporary extraction path).
// Throws InputError "<display>: line N: <libxml2 message>".
XmlDocPtr load_xml(const std::string& path, const std::string& display);

// Validates `doc` against the schema at `xsd_path` (compiled once per path and cached; the
// schemas are the project's own trusted files, their includes resolve next to the XSD).
// Throws InputError "<display>: line N: schema: <message>".
void validate_xml(xmlDoc* doc, const std::string& xsd_path, const std::string& display);

// The same guarantees as load_xml + validate_xml without building the document: the file is
// streamed through libxml2's xmlTextReader with the schema plugged into the parser, so memory is
// bounded by the element being looked at, not by the file (the DOM of a 69 MB modelDescription
// with 400,000 variables is ~600 MB). The caller walks the elements in document order and expands
// only small subtrees.
// Errors keep load_xml/validate_xml's priority: finish() reads the rest of the document and throws
// the first malformed-XML error if there is one, else the first schema violation; call it also
// when the caller's own checks failed (see parse_model_description), so a document that is not
// well-formed or not valid is reported as such wherever the problem is.
class XmlStream {
public:
    // `count_tag` (e.g. "<ScalarVariable"): count its occurrences in the text while the file is
    // scanned for declarations anyway, an upper bound for reserving (it may also occur in comments).
    XmlStream(const std::string& path, const std::string& xsd_path, const std::string& display,
              const char* count_tag = nullptr);
    std::size_t tag_count() const { return tag_count_; }
    ~XmlStream();
    XmlStream(const XmlStream&) = delete;
    XmlStream& operator=(const XmlStream&) = delete;

    // Next node in document order; false at the end. Throws InputError on malformed XML.
    bool read();
    // The node after the current one's subtree (xmlTextReaderNext); false at the end.
    bool skip();
    // Advances to the first element child of the current element (true), or to its end (false).
    bool first_child();
    // From a child of element at depth `parent_depth` (on its start tag, or on its end tag after
    // walking its children), to the next element sibling (true) or to the parent's end (false).
    bool next_sibling(int parent_depth);
    bool at_element() const;  // on a start tag
    int depth() const;
    // The current node; on a start tag, the element with its attributes but no children.
    const xmlNode* node() const;
    // The current element with its whole subtree, valid until the reader moves on.
    const xmlNode* expand();
    void finish();

private:
    static void on_error(void* self, xmlErrorPtr err);
    [[noreturn]] void throw_xml_error() const;
    struct Collect;
    bool advance(bool skip_subtree);
    void release();
    xmlTextReaderPtr reader_ = nullptr;
    xmlSchemaValidCtxtPtr vctxt_ = nullptr;
    xmlExternalEntityLoader saved_loader_ = nullptr;
    std::string display_, xsd_name_;
    struct Error {
        bool set = false;
        int line = 0;
        std::string message;
    } xml_error_, schema_error_;
    std::size_t tag_count_ = 0;
    bool at_end_ = false, failed_ = false, doctype_ = false;
};

// Attribute without namespace (SSP and FMI attributes are unqualified), or nullopt-like "" flag.
bool xml_attr(const xmlNode* node, const char* name, std::string& out);
std::string xml_attr_or(const xmlNode* node, const char* name, const std::string& fallback);
bool xml_is(const xmlNode* node, const char* local_name, const char* ns_href = nullptr);
// "line N" for messages.
std::string xml_where(const xmlNode* node);

}  // namespace rotorsim::master
