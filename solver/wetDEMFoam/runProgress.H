/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::runProgress

Description
    One line of progress for a long run, at write times but at most every
    few seconds of wall time (and always at the end):

        progress: t = 0.35 s (35.0 % of endTime 1 s); particles 9000 in,
        1000 left, discharge stalled: no; DEM 41200 steps/s; wall 12 s,
        about 22 s left

    The time left extrapolates the wall time per simulated second of the
    run so far (a discharge that empties the tank speeds up: it is an upper
    estimate there).

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_runProgress_H
#define wetDEM_runProgress_H

#include "Time.H"
#include "demCloud.H"

#include <chrono>

namespace Foam
{
namespace wetDEM
{

class runProgress
{
    typedef std::chrono::steady_clock clock;

    const Time& time_;
    const demCloud* particles_;
    const scalar minInterval_;
    const clock::time_point start_;
    const scalar startTime_;
    clock::time_point last_;
    long lastSteps_;

    static scalar seconds(clock::duration d)
    {
        return std::chrono::duration<scalar>(d).count();
    }

public:

    //- Lines at most every minInterval seconds of wall time; particles:
    //  the scene (null without one)
    runProgress
    (
        const Time& time,
        const demCloud* particles,
        scalar minInterval = 5
    )
    :
        time_(time),
        particles_(particles),
        minInterval_(minInterval),
        start_(clock::now()),
        startTime_(time.value()),
        last_(start_),
        lastSteps_(particles ? particles->system().stepCount() : 0)
    {}

    //- After each step's writes: a line if it is time for one
    void report()
    {
        const clock::time_point now = clock::now();
        const bool end =
            time_.value() + 0.5*time_.deltaTValue() >= time_.endTime().value();
        if (!end && (!time_.writeTime() || seconds(now - last_) < minInterval_))
        {
            return;
        }
        const scalar t = time_.value(), tEnd = time_.endTime().value();
        const scalar wall = seconds(now - start_);
        Info<< "progress: t = " << t << " s (" << 100*t/max(tEnd, VSMALL)
            << " % of endTime " << tEnd << " s)";
        if (particles_)
        {
            const dem::System& sys = particles_->system();
            const long steps = sys.stepCount();
            Info<< "; particles " << label(sys.particleCount()) << " in, "
                << label(sys.outletLog().size()) << " left, discharge stalled: "
                << (particles_->stalled() ? "yes" : "no") << "; DEM "
                << label((steps - lastSteps_)/max(seconds(now - last_), SMALL))
                << " steps/s";
            lastSteps_ = steps;
        }
        const scalar done = t - startTime_;
        Info<< "; wall " << label(wall) << " s";
        if (done > 0 && !end)
        {
            Info<< ", about " << label(wall/done*(tEnd - t)) << " s left";
        }
        Info<< endl;
        last_ = now;
    }
};

} // End namespace wetDEM
} // End namespace Foam

#endif
