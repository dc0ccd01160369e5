/*---------------------------------------------------------------------------*\
  wetDEMFoam: coupled CFD-DEM for wet particles in a liquid
-------------------------------------------------------------------------------
Description
    The cell that holds a point, searched from a guess: the guess, then its
    face neighbours (a particle moves a fraction of a cell between two
    searches), then the mesh's octree search. -1: the point lies in no cell.

\*---------------------------------------------------------------------------*/

#ifndef wetDEM_findCellNear_H
#define wetDEM_findCellNear_H

#include "polyMesh.H"

namespace Foam
{
namespace wetDEM
{

inline label findCellNear(const polyMesh& mesh, const point& x, label guess)
{
    if (guess >= 0)
    {
        if (mesh.pointInCell(x, guess, polyMesh::FACE_PLANES))
        {
            return guess;
        }
        for (const label nb : mesh.cellCells()[guess])
        {
            if (mesh.pointInCell(x, nb, polyMesh::FACE_PLANES))
            {
                return nb;
            }
        }
    }
    return mesh.findCell(x);
}

} // End namespace wetDEM
} // End namespace Foam

#endif
