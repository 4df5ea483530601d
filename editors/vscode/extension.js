// The Zebedee extension: the highlighting is declarative (package.json's
// grammar); this starts zebc's language server, `<zebedee.server.path> lsp`
// over stdio, for Zebedee documents, and restarts it when the setting changes.
'use strict';
const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

let client;
let watcher;  // *.zbd changes on disk (a USE'd file), for the server

async function start() {
  const command = vscode.workspace.getConfiguration('zebedee').get('server.path') || 'zebc';
  const server = { command, args: ['lsp'], transport: TransportKind.stdio };
  try {
    client = new LanguageClient('zebedee', 'Zebedee (zebc lsp)', { run: server, debug: server }, {
      documentSelector: [
        { scheme: 'file', language: 'zebedee' },
        { scheme: 'untitled', language: 'zebedee' },
        { scheme: 'file', pattern: '**/*.sigml' },
      ],
      synchronize: { fileEvents: watcher },
    });
    await client.start();
  } catch (e) {
    vscode.window.showErrorMessage(`Zebedee: could not start \`${command} lsp\` (setting zebedee.server.path): ${e.message || e}`);
  }
}

async function stop() {
  if (client) await client.stop().catch(() => {});
  client = undefined;
}

function activate(context) {
  watcher = vscode.workspace.createFileSystemWatcher('**/*.zbd');
  context.subscriptions.push(watcher);
  context.subscriptions.push(vscode.workspace.onDidChangeConfiguration(async (e) => {
    if (e.affectsConfiguration('zebedee.server.path')) await stop().then(start);
  }));
  return start();
}

module.exports = { activate, deactivate: stop };
