/* signal_cleanup: an interrupted program (SIGINT, SIGTERM, SIGHUP) removes the temporary files of
 * the outputs it was writing (atomic_file.h's "PATH.tmp") and then ends as the signal would have
 * ended it; the outputs keep their old content. */
#ifndef CUTDRIVE_SIGNAL_CLEANUP_H
#define CUTDRIVE_SIGNAL_CLEANUP_H

/* Registers the output path (copied; at most 8, "-" ignored) and installs the handlers. */
void cd_cleanup_on_signal(const char *path);

#endif
