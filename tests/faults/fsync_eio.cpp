// LD_PRELOAD shim of the fault tests: fsync() and fdatasync() fail with EIO,
// as when the kernel cannot write a file's data back (a failing disk, a full
// network or thin-provisioned volume).
#include <cerrno>

extern "C" int fsync(int)
{
	errno = EIO;
	return -1;
}

extern "C" int fdatasync(int)
{
	errno = EIO;
	return -1;
}
