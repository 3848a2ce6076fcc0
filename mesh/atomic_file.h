// Writes that never leave a half-written output: data goes to a temporary file beside the target (same folder,
// same extension, so format-by-extension writers still work) and is renamed into place only on commit().
#pragma once

#include <string>

namespace texmap {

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
  void commit();  // rename the temporary file onto the target; throws MeshError on failure

 private:
  std::string target_, temp_;
  bool committed_ = false;
  bool replaces_ = false;
  bool flushed_on_commit_ = false;
};

// Buffered binary writer on a FILE*, with errors as MeshError naming the file.
class OutFile {
 public:
  explicit OutFile(const std::string& path, const std::string& display_name);
  // The temporary file of `af`, errors naming its target. When `af`'s commit will flush the file anyway (it replaces
  // one on ext4), the kernel's writeback of what is written starts as it is written (write_behind below).
  explicit OutFile(const AtomicFile& af);
  ~OutFile();
  void write(const void* data, size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  void close();  // flushes; throws on a write error (disk full)

 private:
  std::string name_;
  void* fp_ = nullptr;
  // Write-behind: every kWriteBehind bytes, the kernel is asked to start writing them to disk (sync_file_range,
  // asynchronous; Linux only). Why: ext4 (auto_da_alloc, its default) writes a file back synchronously inside the
  // rename() that replaces an existing file with it, so that a crash cannot leave the target empty: 0.15 s of a
  // 190 MB OBJ, serial, at the very end of a job. Started as the text is written, the same work runs while the other
  // threads format (block_writer.cpp writes from a thread of its own), and rename() finds it done. Not done for a
  // new target, nor on filesystems that do not flush in the rename (XFS, btrfs, tmpfs): there the writeback is the
  // kernel's background work, none of the job's time, and starting it would add I/O to the job.
  static constexpr size_t kWriteBehind = size_t(8) << 20;
  bool write_behind_ = false;
  size_t written_ = 0, started_ = 0;
};

}  // namespace texmap
