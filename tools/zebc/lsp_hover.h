// textDocument/hover, in Markdown:
//   `@NAME`          the site's summary (stdlib/skeleton.json), each of its
//                    forms and the skeleton bone it is on, per side;
//   a bone           after DIR!/NRM!/!: the same for the bone;
//   `#NAME`          (a call or the definition) the macro's signature, the
//                    comment above its definition and where that is;
//   `[dep]`, `DEP`   the default's text, when the sign lowered without
//                    error its type, and the server's `--dep` or `--deps`
//                    that overrides it;
//   an alias         its expression; a `$variable`: its macro or `For`;
//   a USE path       the file it reaches;
//   `KEY_POSTURE`    which key posture of which sign, its duration and, once
//                    the background solver has solved this text, its IK
//                    score and comfort.
// null elsewhere.
#pragma once

#include "ir/sema/lower.h"
#include "tools/zebc/lsp_index.h"
#include "tools/zebc/lsp_vocabulary.h"

namespace zebc::lsp {

// What hovers read beside the document: the body's vocabulary, and the
// lowering options (the DEP overrides of the server's command line).
struct HoverSources {
  const BodyVocabulary& vocabulary;
  const sema::LowerOptions& lower;
};

json hover(const Document& doc, SyntaxIndex& index, const HoverSources& from, Position at);

// "IK score 0.982 · comfort 0.613" (also the inlay hints' text).
std::string figures_text(const SolvedKeyPosture& k);

}  // namespace zebc::lsp
