#include "code_view.h"

#include <sstream>

#include "base/language.h"
#include "graph_sketch.h"

namespace fenyx::gallery {

std::vector<CodeView> codeViews(const CompiledMaterial& m) {
  std::vector<CodeView> views;
  for (const StageOutput& s : m.stages) {
    if (s.stage == Stage::Vertex || s.source.empty()) continue;
    const ir::Module& module =
        s.printsDisplacement && m.optimizedDisplacement ? *m.optimizedDisplacement : m.optimized;
    CodeView view;
    view.title = std::string(languageInfo(s.language).title) + " " + stageInfo(s.stage).name + " stage (" +
                 sourceFileName(m.name, s.language, s.stage) + ")";
    std::istringstream text(s.source);
    size_t line = 0;
    for (std::string t; std::getline(text, t); ++line) {
      CodeLine l{t, ""};
      if (line < s.lineOrigins.size() && s.lineOrigins[line] >= 0 &&
          size_t(s.lineOrigins[line]) < module.origins.size())
        l.node = nodeOfPointer(module.origins[size_t(s.lineOrigins[line])].pointer);
      view.lines.push_back(std::move(l));
    }
    views.push_back(std::move(view));
  }
  return views;
}

}  // namespace fenyx::gallery
