#include "flowcert/apps/output.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace flowcert::app {

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
  if (path == "-") {
    write(std::cout);
    std::cout.flush();
    return;
  }
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path);
    write(out);
    out.flush();
    if (!out) {
      std::remove(temporary.c_str());
      throw std::runtime_error("error while writing " + path);
    }
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw std::runtime_error("cannot move " + temporary + " to " + path);
  }
}

}  // namespace flowcert::app
