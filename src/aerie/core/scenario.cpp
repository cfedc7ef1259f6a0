#include "aerie/core/scenario.hpp"

#include "aerie/core/factory.hpp"
#include "aerie/core/output_handlers.hpp"
#include "aerie/core/player.hpp"
#include "aerie/core/simulation.hpp"
#include "aerie/core/system.hpp"

namespace aerie::core {

namespace {
// The core types register themselves in their own files; referencing one symbol of each
// keeps the linker from dropping those files from the static library when nothing else
// names them (a program may only ever create them through the Factory).
struct CoreTypeAnchors {
  void (*player)(SlotTable<Player>&);
  void (*simulation)(SlotTable<Simulation>&);
  void (*station)(SlotTable<Station>&);
  void (*system)(SlotTable<System>&);
  void (*frame_log)(SlotTable<FrameLogWriter>&);
  void (*stats)(SlotTable<StatsWriter>&);
};
[[gnu::used]] const CoreTypeAnchors kCoreTypeAnchors{
    &Player::declare_slots, &Simulation::declare_slots,     &Station::declare_slots,
    &System::declare_slots, &FrameLogWriter::declare_slots, &StatsWriter::declare_slots};
}  // namespace

std::unique_ptr<Station> build_scenario(const edl::Document& doc, const edl::SourceManager& sources,
                                        edl::Diagnostics& diags) {
  const Factory& factory = Factory::instance();
  const std::size_t errors_before = diags.error_count();
  Builder builder(factory, sources, diags);
  std::unique_ptr<Component> root = builder.build_document(doc, nullptr);
  if (!root || diags.error_count() > errors_before) return nullptr;

  if (dynamic_cast<Station*>(root.get()) != nullptr) {
    return std::unique_ptr<Station>(static_cast<Station*>(root.release()));
  }
  if (dynamic_cast<Simulation*>(root.get()) != nullptr) {
    const TypeInfo* station_type = factory.find("Station");
    auto station = std::make_unique<Station>();
    station->set_origin(station_type, root->location(), root->origin());
    factory.find_slot(*station_type, "simulation")->set(*station, SlotValue(std::move(root)));
    return station;
  }
  diags.error(root->location(), "the top-level form must be a Station or a Simulation, not " +
                                    std::string(root->type_name()));
  return nullptr;
}

std::unique_ptr<Station> load_scenario(const std::filesystem::path& file,
                                       const edl::ReadOptions& options, edl::SourceManager& sources,
                                       edl::Diagnostics& diags) {
  std::optional<edl::Document> doc = edl::read_file(file, options, sources, diags);
  if (!doc) return nullptr;
  return build_scenario(*doc, sources, diags);
}

Simulation& LoadedScenario::sim() const {
  return *station->simulation();
}

std::vector<std::filesystem::path> LoadedScenario::files() const {
  std::vector<std::filesystem::path> out;
  for (const auto& f : sources.files()) {
    if (!f.name.empty() && f.name.front() != '<') out.emplace_back(f.name);
  }
  return out;
}

std::unique_ptr<LoadedScenario> load_scenario(const std::filesystem::path& file,
                                              const edl::ReadOptions& options) {
  auto s = std::make_unique<LoadedScenario>();
  if (std::optional<edl::Document> doc = edl::read_file(file, options, s->sources, s->diags)) {
    s->macros_read = doc->macros_read;
    s->station = build_scenario(*doc, s->sources, s->diags);
  }
  return s;
}

std::unique_ptr<LoadedScenario> load_scenario_text(std::string_view text, std::string_view name,
                                                   const edl::ReadOptions& options) {
  auto s = std::make_unique<LoadedScenario>();
  std::optional<edl::Document> doc = edl::read_string(text, name, options, s->sources, s->diags);
  if (doc) {
    s->macros_read = doc->macros_read;
    s->station = build_scenario(*doc, s->sources, s->diags);
  }
  return s;
}

}  // namespace aerie::core
