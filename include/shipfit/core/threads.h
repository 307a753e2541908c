// The thread count of every parallel job (the fit's Jacobian, sensitivity, Monte Carlo, the study):
// 0 means all cores, the same in the CLI, the GUI, the study and Python.
#ifndef SHIPFIT_CORE_THREADS_H_
#define SHIPFIT_CORE_THREADS_H_

#include <algorithm>
#include <thread>

namespace shipfit {

// std::thread::hardware_concurrency(), at least 1.
inline int AllCores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

// `requested` threads, 0 (or less) = all cores.
inline int ThreadCount(int requested) { return requested > 0 ? requested : AllCores(); }

}  // namespace shipfit

#endif  // SHIPFIT_CORE_THREADS_H_
