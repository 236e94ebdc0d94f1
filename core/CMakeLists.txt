# core: the shared vocabulary (frames.h: Pose, Twist, Wrench, Matrix6d), errors, checks, atomic
# file output, the thread pool. Eigen only.
seaway_module(core DEPS Threads::Threads Eigen3::Eigen)
