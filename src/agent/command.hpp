#pragma once
// `--agent-cmd` as words to start (no shell: the suite starts the program itself, so the exit
// status and the signal it reports are the agent's), the agent file whose SHA-256 the manifest
// records, and the name the agent's rows carry (docs/agent-protocol.md, "The command").
#include <string>
#include <vector>

namespace twofacets::agent {

struct AgentCommand {
  std::string text;                // as given
  std::vector<std::string> words;  // words[0] is the program, looked up on PATH
  std::string file;                // the agent file
  std::string fileSha256;
  // What the run's parameter hash (O4) takes of the command: the program's base name and the
  // arguments, the agent file's word written as <agent-file>, so that the same agent run from
  // another folder or checkout has the same identity (its content is in fileSha256).
  std::string identity;
};

// Splits `text` into words with the shell's quoting ('...', "...", backslash) and nothing else:
// no variables, globs or redirections. An operator the shell would run (| & ; < > ( ) $ `) or an
// unclosed quote is an InputError naming `flag`.
std::vector<std::string> splitCommand(const std::string& text, const std::string& flag);

// The agent file is `agentFile` if given; else, when the program is an interpreter (python3,
// node, Rscript, julia, bash, ...), the first later word naming an existing regular file
// (`python3 my_agent.py --t0 9` gives my_agent.py); else the program itself (`./my_agent conf`
// gives ./my_agent), found on PATH when its word has no '/'. An InputError naming the flag when
// there is no such program or file.
AgentCommand resolveAgentCommand(const std::string& text, const std::string& agentFile, const std::string& flag,
                                 const std::string& fileFlag);

// The default name of the agent's rows: the agent file's stem ("boltzmann_q").
std::string defaultAgentName(const AgentCommand& command);

}  // namespace twofacets::agent
