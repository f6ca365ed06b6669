#include "agent/command.hpp"

#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "core/error.hpp"
#include "io/files.hpp"

namespace twofacets::agent {

namespace fs = std::filesystem;

std::vector<std::string> splitCommand(const std::string& text, const std::string& flag) {
  std::vector<std::string> words;
  std::string word;
  bool inWord = false;
  auto fail = [&](const std::string& why) { throw InputError(flag + " " + text + ": " + why); };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\t') {
      if (inWord) words.push_back(std::move(word));
      word.clear();
      inWord = false;
    } else if (c == '\'') {
      const auto end = text.find('\'', i + 1);
      if (end == std::string::npos) fail("a ' is not closed");
      word += text.substr(i + 1, end - i - 1);
      i = end;
      inWord = true;
    } else if (c == '"') {
      std::size_t j = i + 1;
      for (; j < text.size() && text[j] != '"'; ++j) {
        if (text[j] == '\\' && j + 1 < text.size() && std::string_view("\"\\$`").find(text[j + 1]) != std::string_view::npos)
          ++j;
        else if (text[j] == '$' || text[j] == '`')
          fail(std::string("'") + text[j] + "' inside \"...\" would be expanded by a shell; the suite starts the "
               "command without one (quote it with '...', or put the command in a script)");
        word += text[j];
      }
      if (j == text.size()) fail("a \" is not closed");
      i = j;
      inWord = true;
    } else if (c == '\\') {
      if (i + 1 == text.size()) fail("a \\ ends the command");
      word += text[++i];
      inWord = true;
    } else if (std::string_view("|&;<>()$`\n\r").find(c) != std::string_view::npos) {
      fail(std::string("'") + (c == '\n' ? std::string("\\n") : std::string(1, c)) +
           "' is shell syntax; the suite starts the command without a shell (put pipes, redirections or "
           "variables in a script and give the script)");
    } else {
      word += c;
      inWord = true;
    }
  }
  if (inWord) words.push_back(std::move(word));
  if (words.empty()) throw InputError(flag + ": the command is empty");
  return words;
}

namespace {

// words[0] as execvp finds it: itself if it holds a '/', else the first executable on PATH.
std::string onPath(const std::string& program) {
  if (program.find('/') != std::string::npos) return program;
  const char* path = std::getenv("PATH");
  std::string_view dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  for (;;) {
    const auto colon = dirs.find(':');
    const std::string dir(dirs.substr(0, colon));
    const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    if (colon == std::string_view::npos) return {};
    dirs.remove_prefix(colon + 1);
  }
}

bool isFile(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

// Programs that run a script named later on their command line: for them the script is the
// agent file. "python3.11", "pypy3" and the like count by their prefix.
bool isInterpreter(const std::string& program) {
  const std::string name = fs::path(program).filename().string();
  for (std::string_view p : {"python", "pypy", "node", "nodejs", "deno", "bun", "Rscript", "julia", "ruby", "perl",
                             "php", "lua", "octave", "java", "bash", "sh", "dash", "zsh", "env", "uv", "conda"})
    if (name == p || (name.starts_with(p) && name.find_first_not_of("0123456789.", p.size()) == std::string::npos))
      return true;
  return false;
}

}  // namespace

AgentCommand resolveAgentCommand(const std::string& text, const std::string& agentFile, const std::string& flag,
                                 const std::string& fileFlag) {
  AgentCommand c{text, splitCommand(text, flag), {}, {}, {}};
  std::size_t fileWord = c.words.size();  // the word naming the file, if one does
  if (!agentFile.empty()) {
    if (!isFile(agentFile)) throw InputError(fileFlag + " " + agentFile + ": no such file");
    c.file = agentFile;
    for (std::size_t i = 0; i < c.words.size(); ++i)
      if (c.words[i] == agentFile) fileWord = i;
  } else {
    if (isInterpreter(c.words[0]))
      for (std::size_t i = 1; i < c.words.size() && c.file.empty(); ++i)
        if (isFile(c.words[i])) c.file = c.words[i], fileWord = i;
    if (c.file.empty()) {
      c.file = onPath(c.words[0]);
      fileWord = 0;
      if (!isFile(c.file))
        throw InputError(flag + " " + text + ": no such program '" + c.words[0] + "'" +
                         (c.words[0].find('/') == std::string::npos ? " on PATH" : ""));
    }
  }
  c.fileSha256 = sha256File(c.file, kResultsFileLimit);
  std::string id = fileWord == 0 ? "<agent-file>" : fs::path(c.words[0]).filename().string();
  for (std::size_t i = 1; i < c.words.size(); ++i) {
    id += ' ';
    id += i == fileWord ? std::string("<agent-file>") : c.words[i];
  }
  c.identity = id;
  return c;
}

std::string defaultAgentName(const AgentCommand& command) { return fs::path(command.file).stem().string(); }

}  // namespace twofacets::agent
