#pragma once
// Loading untrusted XML (modelDescription.xml, .ssd, .ssv) safely with libxml2, and validating it
// against the standard's XSD. Shared by the modelDescription parser and the SSP reader so both
// get the same guarantees: no network, no DTD, no entity expansion, first error with its line.
#include <memory>
#include <string>

#include <libxml/tree.h>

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

// Attribute without namespace (SSP and FMI attributes are unqualified), or nullopt-like "" flag.
bool xml_attr(const xmlNode* node, const char* name, std::string& out);
std::string xml_attr_or(const xmlNode* node, const char* name, const std::string& fallback);
bool xml_is(const xmlNode* node, const char* local_name, const char* ns_href = nullptr);
// "line N" for messages.
std::string xml_where(const xmlNode* node);

}  // namespace rotorsim::master
