// FIRST COMMIT STUB: declarations only; bodies follow.
#include "aerie/fdm/xml.hpp"

namespace aerie::fdm {

struct XmlDocument::Impl {
  pugi::xml_document doc;
};

XmlDocument::XmlDocument() = default;
XmlDocument::~XmlDocument() = default;
XmlDocument::XmlDocument(XmlDocument&&) noexcept = default;
XmlDocument& XmlDocument::operator=(XmlDocument&&) noexcept = default;

void LoadReport::error(std::string where, std::string message) {
  diagnostics_.push_back({Diagnostic::Severity::kError, std::move(where), std::move(message)});
  ++error_count_;
}
void LoadReport::warning(std::string where, std::string message) {
  diagnostics_.push_back({Diagnostic::Severity::kWarning, std::move(where), std::move(message)});
}

}  // namespace aerie::fdm
