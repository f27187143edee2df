# Shared by the CLI tests of shading and outputs (environment_option.sh, output_formats.sh);
# sourced. Takes `work`, `failures` and `fail MESSAGE` from oiio_module_support.sh, and adds:
#   pixel FILE X Y        the values of pixel (X, Y) of FILE as oiiotool's statistics of a
#                         1×1 cut print them: floats, "0.500000 0.500000 0.500000" (8- and
#                         16-bit files in [0, 1], OpenEXR as stored)
source "$(dirname "${BASH_SOURCE[0]}")/oiio_module_support.sh"

pixel() {
  oiiotool "$1" --cut "1x1+$2+$3" --printstats 2>&1 | sed -n 's/.*Stats Max: \(.*\) (.*/\1/p' | head -1
}
