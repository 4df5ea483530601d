-- Neovim (0.7 and later) as a client of `zebc lsp`, headless: run by
-- tests/cli/lsp_nvim_test.cpp as
--
--   nvim --headless --clean -n -c 'luafile tests/nvim/lsp_client.lua'
--
-- with ZEBC_BINARY (the zebc to start), ZEBC_SOURCE_DIR (the source tree),
-- ZEBC_LSP_MESSY (a sign out of the canonical layout) and
-- ZEBC_LSP_EXPECTED (what `zebc fmt` makes of it) in the environment. It
-- starts the server the way docs/editors.md tells a user to on 0.7
-- (vim.lsp.start_client + vim.lsp.buf_attach_client), then checks what a
-- user sees: a diagnostic's line, column and code, the hover of a site and
-- of a macro, `gd` on a macro jumping into the file that defines it (a
-- USEd one), and formatting. It exits 0 when every check holds, else 1
-- after printing each failure on stderr.

local failures = {}
local function check(ok, what)
  if not ok then table.insert(failures, what) end
end
local function finish()
  for _, f in ipairs(failures) do io.stderr:write('lsp_client.lua: FAILED: ' .. f .. '\n') end
  io.stderr:write(string.format('lsp_client.lua: %d failure(s)\n', #failures))
  vim.cmd(#failures == 0 and 'qa!' or 'cquit! 1')
end

local zebc = os.getenv('ZEBC_BINARY')
local root = os.getenv('ZEBC_SOURCE_DIR')
local data = root .. '/tests/data/lsp/'
local timeout = 60000

local client_id = vim.lsp.start_client({
  name = 'zebc',
  cmd = { zebc, 'lsp', '--no-solve' },
  root_dir = root,
})
check(client_id ~= nil, 'the client starts')

-- Opens `path` in the current window and attaches the server to it.
local function open(path)
  vim.cmd('edit ' .. vim.fn.fnameescape(path))
  vim.bo.filetype = 'zebedee'
  local buf = vim.api.nvim_get_current_buf()
  vim.lsp.buf_attach_client(buf, client_id)
  return buf
end

local function hover_text(buf, line, character)
  local params = { textDocument = { uri = vim.uri_from_bufnr(buf) }, position = { line = line, character = character } }
  local answers = vim.lsp.buf_request_sync(buf, 'textDocument/hover', params, timeout) or {}
  for _, answer in pairs(answers) do
    if answer.result and answer.result.contents then return answer.result.contents.value end
  end
  return ''
end

-- A diagnostic after accents and a character outside the BMP on its line:
-- Neovim turns the server's UTF-16 column into a byte column.
local errors = open(data .. 'errors.zbd')
check(vim.wait(timeout, function() return #vim.diagnostic.get(errors) >= 3 end, 20), 'diagnostics arrive')
local site
for _, d in ipairs(vim.diagnostic.get(errors)) do
  if d.code == 'Z0201' then site = d end
end
check(site ~= nil, 'a Z0201 diagnostic')
if site then
  local line = vim.api.nvim_buf_get_lines(errors, site.lnum, site.lnum + 1, false)[1]
  check(site.lnum == 9, 'Z0201 on line 10, not ' .. (site.lnum + 1))
  check(site.col == line:find('@PAX', 1, true) - 1, 'Z0201 at byte column ' .. site.col .. ' of: ' .. line)
  check(site.severity == vim.diagnostic.severity.ERROR, 'Z0201 is an error')
  check(site.message:find('did you mean `@PA`', 1, true) ~= nil, 'Z0201 says: ' .. site.message)
end

-- Hovers: a site (its summary in stdlib/skeleton.json) and a macro.
local greeting = open(data .. 'greeting.zbd')
local text = hover_text(greeting, 6, 9)
check(text:find('palm centre', 1, true) and text:find('wrist_r', 1, true), 'hover of @PA: ' .. text)
text = hover_text(greeting, 18, 8)
check(text:find('MACRO wave($h, $dir)', 1, true) and text:find('A raised hand', 1, true), 'hover of #wave: ' .. text)

-- `gd` on #palm_toward opens lib/gestures.zbd at its MACRO line.
vim.api.nvim_win_set_cursor(0, { 6, 4 })
vim.lsp.buf.definition()
check(vim.wait(timeout, function() return vim.api.nvim_buf_get_name(0):find('lib/gestures.zbd', 1, true) ~= nil end, 20),
  'definition jumps to lib/gestures.zbd, not ' .. vim.api.nvim_buf_get_name(0))
local cursor = vim.api.nvim_win_get_cursor(0)
check(cursor[1] == 4 and cursor[2] == 6, string.format('the cursor on `palm_toward`, line 4, not %d:%d', cursor[1], cursor[2]))

-- Formatting: the buffer becomes what `zebc fmt` prints.
local messy = open(os.getenv('ZEBC_LSP_MESSY'))
vim.wait(timeout, function() return vim.lsp.buf_is_attached(messy, client_id) end, 20)
if vim.lsp.buf.format then  -- 0.8 and later
  vim.lsp.buf.format({ bufnr = messy, timeout_ms = timeout })
else
  vim.lsp.buf.formatting_sync(nil, timeout)
end
local expected = table.concat(vim.fn.readfile(os.getenv('ZEBC_LSP_EXPECTED')), '\n')
local got = table.concat(vim.api.nvim_buf_get_lines(messy, 0, -1, false), '\n')
check(got == expected, 'formatted:\n' .. got .. '\nexpected:\n' .. expected)

vim.lsp.stop_client(client_id)
finish()
