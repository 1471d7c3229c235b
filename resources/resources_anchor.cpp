// Anchor translation unit of eiha_resources; the data itself is compiled in by
// qt_add_resources (see CMakeLists.txt) and read through ":/eiha/...".
namespace eiha::resources {
int anchor() { return 0; }
}  // namespace eiha::resources
