# Sourced by the device-*.sh scripts: the environment for running the bundled programs on
# the GPU machine (libraries from bundle/lib, the NVIDIA ICD when the loader finds none),
# a scratch folder $out for results and the folder $final they are packed into.
set -euo pipefail
final=${OUT:-bench-out}
out=$(mktemp -d)
mkdir -p "$final"
export LD_LIBRARY_PATH=$PWD/bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
if [ -z "${VK_DRIVER_FILES:-}" ] && [ -f /usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ]; then
  export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
fi
frames=${FRAMES:-40}
