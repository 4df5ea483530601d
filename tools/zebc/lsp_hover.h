// textDocument/hover, in Markdown:
//   `@NAME`          the site's summary (stdlib/skeleton.json), each of its
//                    forms and the skeleton bone it is on, per side;
//   a bone           after DIR!/NRM!/!: the same for the bone;
//   `#NAME`          (a call or the definition) the macro's signature, the
//                    comment above its definition and where that is;
//   `[dep]`, `DEP`   the default's text and, when the sign lowered without
//                    error, its type;
//   an alias         its expression; a `$variable`: its macro or `For`;
//   a USE path       the file it reaches;
//   `KEY_POSTURE`    which key posture of which sign, its duration and, once
//                    the background solver has solved this text, its IK
//                    score and comfort.
// null elsewhere.
#pragma once

#include "tools/zebc/lsp_index.h"
#include "tools/zebc/lsp_vocabulary.h"

namespace zebc::lsp {

json hover(const Document& doc, SyntaxIndex& index, const BodyVocabulary& vocabulary, Position at);

// "IK score 0.982 · comfort 0.613" (also the inlay hints' text).
std::string figures_text(const SolvedKeyPosture& k);

}  // namespace zebc::lsp
