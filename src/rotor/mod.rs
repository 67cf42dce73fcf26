//! The rotor: model files, Timoshenko shaft elements, rigid disks, supports, assembly of the
//! global matrices and modal analysis (paper §2.2 and the structural part of eq. 15).
