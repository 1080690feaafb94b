// The one source of the targets that only build the precompiled headers
// (rpv_pch_lib, rpv_pch_exe, rpv_pch_test; see rpv_use_pch()).
int main() { return 0; }
