-- A real editor on `weft lsp`: Neovim's built-in LSP client (0.7+), headless. Opens
-- $WEFT_NVIM_FILE, attaches `$WEFT_BIN lsp`, waits for diagnostics, asks for a hover at
-- $WEFT_NVIM_HOVER ("line:col", 0-based), and writes what the editor got to $WEFT_NVIM_OUT:
-- one "diag LINE:COL CODE MESSAGE" line per diagnostic (1-based, as the editor shows them),
-- then "hover TEXT".
local out = os.getenv("WEFT_NVIM_OUT")
local lines = {}
local function finish()
  vim.fn.writefile(lines, out)
  vim.cmd("qall!")
end
local ok, err = pcall(function()
  local file = os.getenv("WEFT_NVIM_FILE")
  vim.cmd("edit " .. vim.fn.fnameescape(file))
  local buf = vim.api.nvim_get_current_buf()
  local client = vim.lsp.start_client({
    name = "weft",
    cmd = { os.getenv("WEFT_BIN"), "lsp" },
    root_dir = vim.fn.fnamemodify(file, ":h"),
  })
  if not client then
    table.insert(lines, "error the client did not start")
    return
  end
  vim.lsp.buf_attach_client(buf, client)
  vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 50)
  for _, d in ipairs(vim.diagnostic.get(buf)) do
    local code = d.code
    if code == nil and d.user_data and d.user_data.lsp then code = d.user_data.lsp.code end
    local message = d.message:gsub("\n", " ")
    table.insert(lines, string.format("diag %d:%d %s %s", d.lnum + 1, d.col + 1, tostring(code), message))
  end
  local l, c = os.getenv("WEFT_NVIM_HOVER"):match("(%d+):(%d+)")
  local params = { textDocument = { uri = vim.uri_from_bufnr(buf) }, position = { line = tonumber(l), character = tonumber(c) } }
  local replies = vim.lsp.buf_request_sync(buf, "textDocument/hover", params, 10000) or {}
  for _, r in pairs(replies) do
    if r.result and r.result.contents then
      table.insert(lines, "hover " .. (r.result.contents.value or ""):gsub("\n", " "))
    end
  end
  vim.lsp.stop_client(client)
end)
if not ok then table.insert(lines, "error " .. tostring(err)) end
finish()
