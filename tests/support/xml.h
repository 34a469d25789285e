// Parsing FlowCert's SVG and HTML with a real XML parser (libxml2, strict: no recovery, no
// network) and querying them with XPath. Elements are matched by local-name() so the SVG and
// XHTML namespaces need no registration.
#pragma once

#include <libxml/parser.h>
#include <libxml/xpath.h>

#include <memory>
#include <string>
#include <vector>

namespace flowcert::testing {

class XmlDocument {
 public:
  explicit XmlDocument(const std::string& text) {
    xmlResetLastError();
    doc_ = xmlReadMemory(text.data(), static_cast<int>(text.size()), "input.xml", "UTF-8",
                         XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    if (!doc_) {
      const xmlError* e = xmlGetLastError();
      error_ = e && e->message ? std::string(e->message) + " at line " + std::to_string(e->line) : "parse failed";
    }
  }
  ~XmlDocument() {
    if (doc_) xmlFreeDoc(doc_);
  }
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  bool ok() const { return doc_ != nullptr; }
  const std::string& error() const { return error_; }
  std::string root_name() const { return doc_ ? reinterpret_cast<const char*>(xmlDocGetRootElement(doc_)->name) : ""; }

  /// Number of nodes the XPath expression selects.
  std::size_t count(const std::string& xpath) const { return values(xpath).size(); }
  /// String values of the selected nodes (attribute values, text content).
  std::vector<std::string> values(const std::string& xpath) const {
    std::vector<std::string> out;
    if (!doc_) return out;
    std::unique_ptr<xmlXPathContext, decltype(&xmlXPathFreeContext)> context(xmlXPathNewContext(doc_),
                                                                             xmlXPathFreeContext);
    std::unique_ptr<xmlXPathObject, decltype(&xmlXPathFreeObject)> result(
        xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(xpath.c_str()), context.get()), xmlXPathFreeObject);
    if (!result || !result->nodesetval) return out;
    for (int i = 0; i < result->nodesetval->nodeNr; ++i) {
      xmlChar* s = xmlNodeGetContent(result->nodesetval->nodeTab[i]);
      out.emplace_back(s ? reinterpret_cast<const char*>(s) : "");
      xmlFree(s);
    }
    return out;
  }

 private:
  xmlDocPtr doc_ = nullptr;
  std::string error_;
};

/// XPath for elements named `name` ("*": any name; any namespace) whose class list holds `klass`.
inline std::string with_class(const std::string& name, const std::string& klass) {
  const std::string has_class = "contains(concat(' ', normalize-space(@class), ' '), ' " + klass + " ')";
  return name == "*" ? "//*[" + has_class + "]" : "//*[local-name()='" + name + "' and " + has_class + "]";
}

}  // namespace flowcert::testing
