// Closes CgalHeadersBegin.h: the project's warnings apply again.
#pragma GCC diagnostic pop
