#pragma once
// The run state of a model or a control law: what it keeps from one call to the next beyond the
// integrated state (a radiation memory's history, vortex-lattice wakes, a sampled law's held
// output, a learner's weights and its optimiser's moments), held in the run's State
// (system/model.h) after MuJoCo's mjData, so that the Model stays const during a run, a State
// copied is a whole snapshot (the studio's playback), and a checkpoint is the State written out
// (seaway run --checkpoint-every, --resume).

#include <cstddef>
#include <memory>
#include <vector>

#include "seaway/error.h"

namespace seaway::system {

// Reads back the numbers a model or a control law saved of its run state. Throws InputError
// when the checkpoint holds fewer than asked for (a checkpoint of another case).
class RunStateReader {
 public:
  RunStateReader(const double* data, std::size_t size) : m_p(data), m_end(data + size) {}
  double next() {
    need(1);
    return *m_p++;
  }
  void next(double* out, std::size_t n) {
    need(n);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = *m_p++;
  }
  bool done() const { return m_p == m_end; }

 private:
  void need(std::size_t n) const {
    if (static_cast<std::size_t>(m_end - m_p) < n)
      throw InputError("the checkpoint holds less than this case's models keep (another case?)");
  }
  const double* m_p;
  const double* m_end;
};

// One model's (or law's) run state. save() writes it as numbers and load() reads them back in
// the same order, into data made by the same model (its sizes are the model's).
class ModelData {
 public:
  virtual ~ModelData() = default;
  virtual std::unique_ptr<ModelData> clone() const = 0;
  virtual void save(std::vector<double>& out) const = 0;
  virtual void load(RunStateReader& in) = 0;

 protected:
  ModelData() = default;
  ModelData(const ModelData&) = default;
  ModelData& operator=(const ModelData&) = default;
};

// Cloned by copy: struct MyData : ModelDataOf<MyData> { ... }.
template <class T>
class ModelDataOf : public ModelData {
 public:
  std::unique_ptr<ModelData> clone() const override {
    return std::make_unique<T>(static_cast<const T&>(*this));
  }
};

// The run states of a list of models or laws, one entry each (null where one keeps none),
// copied deeply.
class RunData {
 public:
  RunData() = default;
  RunData(const RunData& o) { *this = o; }
  RunData& operator=(const RunData& o) {
    if (this != &o) {
      m_items.clear();
      for (const auto& d : o.m_items)
        m_items.push_back(d ? d->clone() : nullptr);
    }
    return *this;
  }
  RunData(RunData&&) = default;
  RunData& operator=(RunData&&) = default;

  void add(std::unique_ptr<ModelData> d) { m_items.push_back(std::move(d)); }
  std::size_t size() const { return m_items.size(); }
  ModelData* operator[](std::size_t i) const { return m_items[i].get(); }
  void save(std::size_t i, std::vector<double>& out) const {
    if (m_items[i])
      m_items[i]->save(out);
  }
  void load(std::size_t i, RunStateReader& in) {
    if (m_items[i])
      m_items[i]->load(in);
  }

 private:
  std::vector<std::unique_ptr<ModelData>> m_items;
};

}  // namespace seaway::system
