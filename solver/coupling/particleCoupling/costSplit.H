/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Class
    Foam::wetDEM::costSplit

Description
    Wall-clock cost of each part of a coupling step, accumulated over the
    current write interval and over the whole run:

        DEM     the DEM sub-steps of one fluid step (demCloud::evolve)
        locate  each particle's cell (incremental, demCloud::locate, which
                also stops a run whose particles left the mesh) and, for the
                divided kernel, the cells of its sub-points
        eps     the fluid fraction from the particles (accumulation,
                smoothing, floor)
        drag    the drag coefficients at the particles and the exchange
                fields K, Us mapped with the kernel
        fluid   the PIMPLE loop (momentum and pressure)
        forces  the forces on the particles from the new flow
        other   the rest of the step (Courant number, writing, ...)

    Timed with std::chrono::steady_clock (wall time: on a shared machine the
    figures include waiting for the core). Printed at every write time for
    the interval and at the end of the run for the whole run.

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_costSplit_H
#define wetDEM_costSplit_H

#include "Ostream.H"

#include <array>
#include <chrono>
#include <cstdio>

namespace Foam
{
namespace wetDEM
{

class costSplit
{
public:

    enum part { dem, locate, eps, drag, fluid, forces, nParts };

    typedef std::chrono::steady_clock clock;

    //- Adds the time from construction to destruction to one part
    class scope
    {
        costSplit& c_;
        part p_;
        clock::time_point t0_;

    public:

        scope(costSplit& c, part p) : c_(c), p_(p), t0_(clock::now()) {}
        ~scope()
        {
            c_.add(p_, seconds(t0_));
        }
    };

private:

    struct sums
    {
        std::array<double, nParts> part{};
        double step = 0;
        long steps = 0;
    };

    sums interval_, total_;
    clock::time_point stepStart_;
    bool inStep_ = false;

    static const char* name(int p)
    {
        static const char* names[nParts] =
            {"DEM", "locate", "eps", "drag", "fluid", "forces"};
        return names[p];
    }

    static void print(Ostream& os, const char* what, const sums& s, long particles)
    {
        if (s.steps == 0 || s.step <= 0)
        {
            return;
        }
        char buf[128];
        const double perStep = 1e3*s.step/s.steps;
        std::snprintf(buf, sizeof buf, "%.3f ms", perStep);
        os  << "cost split (wall, " << what << ", " << label(s.steps)
            << " coupling steps, " << label(particles) << " particles): per step "
            << buf << ":";
        double known = 0;
        for (int p = 0; p < nParts; ++p)
        {
            known += s.part[p];
            std::snprintf
            (
                buf, sizeof buf, " %s %.3f ms (%.1f %%)", name(p),
                1e3*s.part[p]/s.steps, 100*s.part[p]/s.step
            );
            os  << buf;
        }
        std::snprintf
        (
            buf, sizeof buf, " other %.3f ms (%.1f %%)",
            1e3*(s.step - known)/s.steps, 100*(s.step - known)/s.step
        );
        os  << buf << endl;
    }

public:

    //- Seconds since t0
    static double seconds(clock::time_point t0)
    {
        return std::chrono::duration<double>(clock::now() - t0).count();
    }

    void add(part p, double seconds)
    {
        interval_.part[p] += seconds;
        total_.part[p] += seconds;
    }

    //- Forget everything (e.g. the set-up's first coupling)
    void reset()
    {
        interval_ = sums();
        total_ = sums();
        inStep_ = false;
    }

    //- Brackets one coupling (fluid) step
    void startStep()
    {
        stepStart_ = clock::now();
        inStep_ = true;
    }

    void endStep()
    {
        if (!inStep_)
        {
            return;
        }
        const double s = seconds(stepStart_);
        interval_.step += s;
        total_.step += s;
        ++interval_.steps;
        ++total_.steps;
        inStep_ = false;
    }

    //- The interval since the last call, then reset it
    void writeInterval(Ostream& os, long particles)
    {
        print(os, "this write interval", interval_, particles);
        interval_ = sums();
    }

    void writeTotal(Ostream& os, long particles) const
    {
        print(os, "whole run", total_, particles);
    }

    double total(part p) const { return total_.part[p]; }
    double totalStep() const { return total_.step; }
    long steps() const { return total_.steps; }
};

} // End namespace wetDEM
} // End namespace Foam

#endif
