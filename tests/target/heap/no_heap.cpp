// Control for the heap probes: the same build path with no allocation must link, so a failing probe proves the
// allocation, not a broken command.
namespace {
int volatile kept = 0;
}

int main() {
  kept = 4;
  return kept == 4 ? 0 : 1;
}
