// Writes that never leave a half-written output: data goes to a temporary file beside the target (same folder,
// same extension, so format-by-extension writers still work) and is renamed into place only on commit().
#pragma once

#include <string>

namespace texmap {

// Whether large files are written past the page cache (O_DIRECT; see OutFile below). Auto: on local disk filesystems
// (ext2/3/4, XFS, btrfs), not on tmpfs (memory either way) nor on network or FUSE mounts (each write would wait on
// the server). On: wherever the filesystem takes it. Off: never. A process-wide setting (the CLI's --direct-write).
enum class DirectWrite { Auto, On, Off };
void set_direct_write(DirectWrite mode);
DirectWrite direct_write();

// What commit() does with a large file it replaces (a regular file of kFreeLaterBytes or more with no other link).
// Now: rename() frees it, and the job waits for that. Background: it is kept by a hidden second name in its folder
// (".STEM.old-PID-TAG.EXT") while rename() puts the new file in place, and that name is then removed by `rm` in a
// process of its own (its own session, stdin/stdout/stderr on /dev/null, no other descriptor), which the job does not
// wait for. Why: freeing a file's blocks can take long. On the project's machines (ext4 mounted with `discard`) the
// rename that replaced a 190 MB OBJ took 43 ms, the disk discarding its blocks, at the very end of the job; a new
// target's rename takes 0.1 ms. What it costs: the old file's space comes back a moment after the job ends, not
// before. Where `rm` cannot be started, or the hidden name cannot be made (no hard links), commit() frees the file
// itself. A process-wide setting; the library's default is Now (a program using it gets no child process it did
// not ask for); the CLI's --free-replaced sets Background by default.
enum class FreeReplaced { Now, Background };
constexpr long long kFreeLaterBytes = 16LL << 20;
void set_free_replaced(FreeReplaced mode);
FreeReplaced free_replaced();
// The program Background starts, as PROGRAM -f -- PATH: /bin/rm. (Tests give one that waits for their signal, to see
// the hidden name before it goes.)
void set_remover(const std::string& program);

class AtomicFile {
 public:
  explicit AtomicFile(std::string target);  // throws MeshError if the folder is not writable
  ~AtomicFile();                            // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_; }
  const std::string& target() const { return target_; }
  bool replaces() const { return replaces_; }  // the target existed when this was made: commit() replaces it
  // commit() will have the kernel write the new file back at once: it replaces a file on ext2/3/4, whose
  // auto_da_alloc (the default) does so in the rename. (Other filesystems defer it, as for any new file.)
  bool flushed_on_commit() const { return flushed_on_commit_; }
  // Files written to it may go past the page cache (direct_write() and the folder's filesystem allow it).
  bool direct_ok() const { return direct_ok_; }
  void commit();  // rename the temporary file onto the target; throws MeshError on failure

 private:
  std::string target_, temp_;
  std::string tag_;  // PID-RANDOM, in the temporary file's name (and the hidden name of a file freed later)
  bool committed_ = false;
  bool replaces_ = false;
  bool flushed_on_commit_ = false;
  bool direct_ok_ = false;
};

// Buffered binary writer, with errors as MeshError naming the file.
class OutFile {
 public:
  explicit OutFile(const std::string& path, const std::string& display_name);
  // The temporary file of `af`, errors naming its target. A large file is written past the page cache (direct below);
  // otherwise, when `af`'s commit will flush the file anyway (it replaces one on ext4), the kernel's writeback of what
  // is written starts as it is written (write_behind below).
  explicit OutFile(const AtomicFile& af);
  ~OutFile();
  OutFile(const OutFile&) = delete;
  OutFile& operator=(const OutFile&) = delete;
  void write(const void* data, size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  void close();  // flushes; throws on a write error (disk full)
  bool wrote_direct() const { return wrote_direct_; }  // some of the file went to the disk past the page cache

  // Bytes buffered before a write; a file that outgrows it is written directly when the file allows it.
  static constexpr size_t kBufferBytes = size_t(4) << 20;

 private:
  void flush_buffer();  // writes the whole buffer (kBufferBytes, or less at close)
  std::string name_;
  int fd_ = -1;
  char* buf_ = nullptr;  // kBufferBytes, aligned for direct I/O
  size_t used_ = 0;      // bytes in buf_
  size_t written_ = 0;   // bytes handed to the kernel
  // Direct: from the first full buffer on, a file written through an AtomicFile whose direct_ok() is set is written
  // with O_DIRECT (Linux; always whole, aligned buffers; the last partial one without). Why: the copy into the page
  // cache and the cache's fresh memory are saved. Right after Blender, the 190 MB OBJ's write stage took 0.243 ->
  // 0.209 s (medians of 5) and the whole job 0.76 -> 0.73 s (medians of 10); in four more runs of 5 to 8 the job was
  // 10-30 ms faster each time (tests/bench/ab_between_blender.sh); warm, the same. What it costs: a program that reads
  // the file next reads it from the disk. Where the filesystem refuses O_DIRECT (EINVAL), the file is written through
  // the page cache.
  bool may_direct_ = false, direct_ = false, wrote_direct_ = false;
  // Write-behind (a file written through the page cache): every kWriteBehind bytes, the kernel is asked to start
  // writing them to disk (sync_file_range, asynchronous; Linux only). Why: ext4 (auto_da_alloc, its default) writes a
  // file back synchronously inside the rename() that replaces an existing file with it, so that a crash cannot leave
  // the target empty: 0.15 s of a 190 MB OBJ, serial, at the very end of a job. Started as the text is written, the
  // same work runs while the other threads format (block_writer.cpp writes from a thread of its own), and rename()
  // finds it done. Not done for a new target, nor on filesystems that do not flush in the rename (XFS, btrfs, tmpfs):
  // there the writeback is the kernel's background work, none of the job's time, and starting it would add I/O to
  // the job.
  static constexpr size_t kWriteBehind = size_t(8) << 20;
  bool write_behind_ = false;
  size_t started_ = 0;
};

}  // namespace texmap
