#pragma once
// Searches still running when the process exits. A query a host destroyed goes on unwinding on
// kpmp's threads (session/background_release.hpp), and one it never destroyed goes on searching;
// meanwhile exit() destroys the static objects OMPL made on first use (the planners' self-
// configuration, for one), which such a thread may still be using. So the first query makes
// those statics, then an object whose destruction at exit comes before theirs (and after the
// release thread's): it stops every query still alive and waits (a few seconds at most) until
// their searches have returned.
namespace kpmp
{
    class SlicedQuery;

    /// Makes OMPL's first-use statics and then the exit drain, once: call it before anything that
    /// must be destroyed before the drain (the release thread).
    void armExitDrain();

    /// A query the drain stops at exit, from its construction until its destruction begins.
    class DrainedQuery
    {
    public:
        explicit DrainedQuery(SlicedQuery &query);
        ~DrainedQuery();
        DrainedQuery(const DrainedQuery &) = delete;
        DrainedQuery &operator=(const DrainedQuery &) = delete;
        /// The query is being destroyed: the drain no longer stops it.
        void withdraw();

    private:
        SlicedQuery *query_;
    };

    /// A query's search thread, from before it starts until it returns: the drain waits for it.
    class RunningSearch
    {
    public:
        RunningSearch();
        ~RunningSearch();
        RunningSearch(const RunningSearch &) = delete;
        RunningSearch &operator=(const RunningSearch &) = delete;
    };
}  // namespace kpmp
