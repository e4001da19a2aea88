// compute rollkin/contacts: its per-evaluation storage (see compute_rollkin_contacts.h), shared
// by its translation units. Every buffer grows to the largest contact and atom counts seen and is
// reused: nothing is allocated per evaluation after that.
#pragma once

#include "compute_rollkin_contacts.h"
#include "compute_rollkin_contacts_walk.h"

#include <rollkin/status.hpp>

#include <cstddef>
#include <vector>

namespace rollkin_lammps {

/// The candidate pairs of the neighbour list, the contact list of the last evaluation (p, q:
/// local atom indices) and the batched kernels' outputs and statuses.
struct ComputeRollkinContacts::Workspace {
  ContactWalk walk;                     // the candidates of the current neighbour-list build
  std::size_t m = 0;                    // contacts
  std::vector<int> p, q;                // size >= walk.size()
  std::vector<double> values;           // the statistics' measures, SoA: W rows of m (evaluate)
  std::vector<double> modes;            // with modes yes: their values in evaluate (unused)
  std::vector<rollkin::Status> status;  // the batched kernels' statuses

  std::size_t memory() const {
    return walk.memory() + (values.capacity() + modes.capacity()) * sizeof(double) +
           (p.capacity() + q.capacity()) * sizeof(int) + status.capacity() * sizeof(rollkin::Status);
  }
};

/// Grows v to at least n elements (by a quarter more, so that a slowly growing count does not
/// reallocate every evaluation); never shrinks.
template <class T>
void grow(std::vector<T> &v, std::size_t n) {
  if (v.size() < n) v.resize(n + n / 4);
}

}  // namespace rollkin_lammps
