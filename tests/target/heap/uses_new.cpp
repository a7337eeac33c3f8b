// Heap probe: uses operator new (as std::vector, std::string, std::function would). Linked like the production
// image, it must fail to link: libstdc++'s operator new calls malloc, which is wrapped away.
namespace {
int* volatile kept = nullptr;
}

int main() {
  kept = new int[4];
  return kept == nullptr ? 1 : 0;
}
