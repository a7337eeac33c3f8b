// Heap probe: calls malloc. Linked like the production image (module layout, heap wrapped), it must fail to link.
#include <cstdlib>

namespace {
void* volatile kept = nullptr;  // volatile: the allocation must not be optimised away
}

int main() {
  kept = std::malloc(16);
  return kept == nullptr ? 1 : 0;
}
