#pragma once
// Typed errors of the library. Only main() catches them; each message is one
// line naming the file, the element and the reason (contract §1, "Bad input").

#include <stdexcept>
#include <string>

namespace penumbra {

/// Any refusal of the library's input: scene files, mesh files, point files.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A scene file (or a mesh file it names) that breaks the contract.
class SceneError : public InputError {
 public:
  using InputError::InputError;
};

/// A probe points file that breaks the contract (contract §2, `probe`).
class PointsError : public InputError {
 public:
  using InputError::InputError;
};

/// A request the code cannot satisfy (not an input fault).
class UnsupportedError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A long computation stopped because its progress callback asked it to
/// (MesherOptions::progress): nothing it was building is usable.
class OperationCancelled : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace penumbra
