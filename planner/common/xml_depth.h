#pragma once
/// @file
/// A guard in front of recursive XML parsers: TinyXML 2.6 (under urdfdom) recurses once per nested
/// element, so 100,000 nested elements overflow the stack. XmlNestingDepth scans the text without
/// recursion; CheckXmlNesting refuses a document nested deeper than a URDF ever is.

#include <string>

namespace manitour {

/// Deepest element nesting of `xml` (0 for no element), skipping comments, CDATA, processing
/// instructions, declarations and quoted attribute values. Malformed text is scanned as far as it
/// goes (the parser reports it).
int XmlNestingDepth(const std::string& xml);

/// Default limit: a URDF nests robot > link > visual > geometry > mesh, about 6 deep.
inline constexpr int kMaxXmlDepth = 256;

/// @throws InputError "SOURCE: XML elements nested N deep, more than the LIMIT allowed".
void CheckXmlNesting(const std::string& xml, const std::string& source,
                     int max_depth = kMaxXmlDepth);

}  // namespace manitour
