// The model builder (libuvms/model/model.hpp): URDF text through urdfdom
// and our checks, then the model YAML, as uvms_mission and uvms_kin build
// the model. The input is the URDF, then a NUL byte and the model YAML; an
// input without a NUL is a URDF checked against apps/config's
// girona1000_model.yaml. Rejections are ModelError or ConfigError (both
// documented); whatever builds is a tree of frames stored parents first,
// with ordered joint limits (infinite only for continuous joints) and
// indices within nq and nv.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "libuvms/config/config_node.hpp"
#include "libuvms/model/model.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace uvms;

const std::string& girona1000ModelYaml() {
  static const std::string text = [] {
    std::ifstream in(std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000_model.yaml");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
  }();
  return text;
}

void checkModel(const Model& model) {
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const int parent = model.frames[f].parent;
    UVMS_FUZZ_CHECK(parent < static_cast<int>(f));
    UVMS_FUZZ_CHECK(f == 0 || parent >= 0);
  }
  for (const Joint& joint : model.joints) {
    UVMS_FUZZ_CHECK(!std::isnan(joint.lower) && !std::isnan(joint.upper) &&
                    joint.lower <= joint.upper);
    UVMS_FUZZ_CHECK(joint.q_index < model.nq && joint.zeta_index < model.nv);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find('\0');
  const std::string urdf = input.substr(0, split);
  const std::string yaml =
      split == std::string::npos ? girona1000ModelYaml() : input.substr(split + 1);
  try {
    checkModel(buildModelFromText(urdf, "fuzz.urdf", yaml, "fuzz_model.yaml"));
  } catch (const ModelError&) {
  } catch (const ConfigError&) {
  }
  return 0;
}
