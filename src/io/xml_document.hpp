#pragma once
// libxml2 for the route-exchange files (io/route_rtz.cpp, io/route_s421.cpp), inside io/ only: a
// checked xmlTextWriter into memory (escaping and nesting by construction), and the parsed tree
// with the helpers the readers share. Not installed.
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlwriter.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "dqsd/io/input_error.hpp"

namespace dqsd::io::xml {

inline const xmlChar* X(const char* s) {
  return reinterpret_cast<const xmlChar*>(s);
}

/// A thin RAII wrapper of xmlTextWriter into a memory buffer; every call checked.
class Writer {
 public:
  Writer() : buf_(xmlBufferCreate()), w_(buf_ ? xmlNewTextWriterMemory(buf_, 0) : nullptr) {
    if (!w_) throw std::runtime_error("libxml2: cannot create an XML writer");
    xmlTextWriterSetIndent(w_, 1);
    xmlTextWriterSetIndentString(w_, X("  "));
    check(xmlTextWriterStartDocument(w_, "1.0", "UTF-8", nullptr));
  }
  ~Writer() {
    if (w_) xmlFreeTextWriter(w_);
    if (buf_) xmlBufferFree(buf_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  void start(const char* element) { check(xmlTextWriterStartElement(w_, X(element))); }
  void end() { check(xmlTextWriterEndElement(w_)); }
  void attr(const char* name, const std::string& value) {
    check(xmlTextWriterWriteAttribute(w_, X(name), X(value.c_str())));
  }
  /// <element>text</element>
  void element(const char* element, const std::string& text) {
    check(xmlTextWriterWriteElement(w_, X(element), X(text.c_str())));
  }
  std::string finish() {
    check(xmlTextWriterEndDocument(w_));
    xmlFreeTextWriter(w_);  // flushes into the buffer
    w_ = nullptr;
    return std::string(reinterpret_cast<const char*>(xmlBufferContent(buf_)),
                       static_cast<std::size_t>(xmlBufferLength(buf_)));
  }

 private:
  static void check(int rc) {
    if (rc < 0) throw std::runtime_error("libxml2: writing an XML document failed");
  }
  xmlBufferPtr buf_;
  xmlTextWriterPtr w_;
};

using Document = std::unique_ptr<xmlDoc, decltype(&xmlFreeDoc)>;

/// The parsed file (no network, no entity loading); not well-formed: an InputError naming the
/// file and libxml2's line and message.
inline Document parse_file(const std::string& path) {
  Document doc(
      xmlReadFile(path.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      &xmlFreeDoc);
  if (!doc) {
    const xmlError* e = xmlGetLastError();
    throw InputError(path, e ? e->line : 0, "", "",
                     std::string("not a well-formed XML file") +
                         (e && e->message ? std::string(": ") + e->message : ""));
  }
  return doc;
}

inline std::string name_of(const xmlNode* n) {
  return reinterpret_cast<const char*>(n->name);
}

inline int line_of(const xmlNode* n) {
  return static_cast<int>(xmlGetLineNo(n));
}

/// The namespace URI of an element, empty when it has none.
inline std::string namespace_of(const xmlNode* n) {
  return n->ns && n->ns->href ? reinterpret_cast<const char*>(n->ns->href) : "";
}

/// An unqualified attribute's value.
inline std::optional<std::string> attribute(const xmlNode* n, const char* name) {
  xmlChar* v = xmlGetNoNsProp(n, X(name));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

/// An attribute in namespace ns (gml:id, xlink:href).
inline std::optional<std::string> attribute(const xmlNode* n, const char* name, const char* ns) {
  xmlChar* v = xmlGetNsProp(n, X(name), X(ns));
  if (!v) return std::nullopt;
  std::string s(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return s;
}

/// The child elements with this local name, in document order (any namespace).
inline std::vector<const xmlNode*> children(const xmlNode* n, const char* name) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && name_of(c) == name) out.push_back(c);
  }
  return out;
}

/// The first child element with this local name, or null.
inline const xmlNode* child(const xmlNode* n, const char* name) {
  for (const xmlNode* c = n->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE && name_of(c) == name) return c;
  }
  return nullptr;
}

/// An element's text, without leading and trailing white space.
inline std::string text_of(const xmlNode* n) {
  xmlChar* v = xmlNodeGetContent(n);
  std::string s = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  const std::size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

/// A finite decimal number, else an InputError naming the file, the line, the field and the
/// value (strtod alone would take "nan", "inf" and hexadecimal).
inline double number(const std::string& path, const xmlNode* n, const std::string& field,
                     const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  const bool plain = v.find_first_not_of("0123456789+-.eE") == std::string::npos;
  if (v.empty() || !plain || end != v.c_str() + v.size() || !std::isfinite(d)) {
    throw InputError(path, line_of(n), field, v, "not a number");
  }
  return d;
}

/// A number written with a fixed count of decimals (the route files' attribute and element text).
inline std::string number(double v, int decimals) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << v;
  return o.str();
}

/// A depth rounded up to 0.1 m (one decimal, as RTZ's and S-421's depths are written): a safety
/// depth is never written shallower than it is.
inline std::string depth_up(double m) {
  return number(std::ceil(m * 10.0 - 1e-9) / 10.0, 1);
}

}  // namespace dqsd::io::xml
