// A real TextMate client for zebc's tests: loads the Zebedee grammar
// (editors/zebedee.tmLanguage.json) with vscode-textmate, the engine of VS
// Code, on the Oniguruma regular expressions of vscode-oniguruma (its WASM
// build), tokenizes every line of each .zbd file named on the command line,
// the rule stack carried from line to line as the editor does, and prints
// one line per token that is not only whitespace (the lexer's: spaces, tabs,
// form feeds; a vertical tab is a bad character, and shown):
//   node textmate_tokens.mjs GRAMMAR.json a.zbd [b.zbd ...]
//   -> 9:1 "SEQUENCE" keyword.control.sequence.zebedee
//      9:10 "\"" string.quoted.double.zebedee punctuation.definition.string.begin.zebedee
// that is LINE:COL (1-based; the column in UTF-16 code units, VS Code's),
// the token's text as a JSON string (tokens may hold spaces), and every
// scope of the token after the root source.zebedee, outermost first, joined
// by a space (the last one is the most specific; `source.zebedee` alone for
// a token in no rule). With several files, each file's tokens follow a line
// `== FILE`. Deterministic: the output depends only on the grammar and the
// files. Exit code 1 on any error.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import vsctm from 'vscode-textmate';
import oniguruma from 'vscode-oniguruma';

const require = createRequire(import.meta.url);

async function loadGrammar(grammarPath) {
  const wasm = readFileSync(require.resolve('vscode-oniguruma/release/onig.wasm'));
  await oniguruma.loadWASM(wasm.buffer.slice(wasm.byteOffset, wasm.byteOffset + wasm.byteLength));
  const onigLib = Promise.resolve({
    createOnigScanner: (patterns) => new oniguruma.OnigScanner(patterns),
    createOnigString: (s) => new oniguruma.OnigString(s),
  });
  const raw = vsctm.parseRawGrammar(readFileSync(grammarPath, 'utf8'), grammarPath);
  const registry = new vsctm.Registry({
    onigLib,
    loadGrammar: async (scopeName) => (scopeName === raw.scopeName ? raw : null),
  });
  const grammar = await registry.loadGrammar(raw.scopeName);
  if (!grammar) throw new Error(`${grammarPath}: no grammar for ${raw.scopeName}`);
  return { grammar, root: raw.scopeName };
}

function tokensOf(grammar, root, text) {
  const out = [];
  let stack = vsctm.INITIAL;
  const lines = text.split(/\r?\n/);
  if (lines.length > 0 && lines[lines.length - 1] === '') lines.pop();
  lines.forEach((line, i) => {
    const result = grammar.tokenizeLine(line, stack);
    for (const token of result.tokens) {
      const piece = line.slice(token.startIndex, token.endIndex);
      if (/^[ \t\f]*$/.test(piece)) continue;  // the lexer's whitespace (WS)
      const scopes = token.scopes[0] === root ? token.scopes.slice(1) : token.scopes;
      out.push(`${i + 1}:${token.startIndex + 1} ${JSON.stringify(piece)} ${scopes.length ? scopes.join(' ') : root}`);
    }
    stack = result.ruleStack;
  });
  return out;
}

async function main(argv) {
  if (argv.length < 2) {
    process.stderr.write('usage: node textmate_tokens.mjs GRAMMAR.json FILE.zbd...\n');
    process.exit(1);
  }
  const [grammarPath, ...files] = argv;
  const { grammar, root } = await loadGrammar(grammarPath);
  const out = [];
  for (const file of files) {
    if (files.length > 1) out.push(`== ${file}`);
    out.push(...tokensOf(grammar, root, readFileSync(file, 'utf8')));
  }
  process.stdout.write(out.map((l) => `${l}\n`).join(''));
}

main(process.argv.slice(2)).catch((e) => {
  process.stderr.write(`textmate_tokens.mjs: ${e.stack || e}\n`);
  process.exit(1);
});
