#include "ZoltanPartitioner.hpp"

#include <zoltan.h>

#include "core/error.hpp"

namespace Spume {

namespace {

int numObjects(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<int>(static_cast<ZoltanPartitioner*>(data)->x_->size());
}

void objectList(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int wdim, float* weights, int* ierr) {
  const auto& z = *static_cast<ZoltanPartitioner*>(data);
  const std::size_t n = z.x_->size();
  for (std::size_t i = 0; i < n; ++i) {
    gids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
    lids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
    if (wdim > 0) weights[i] = static_cast<float>((*z.w_)[i]);
  }
  *ierr = ZOLTAN_OK;
}

int numGeometry(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<ZoltanPartitioner*>(data)->dimension_;
}

void geometry(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int dim, double* out, int* ierr) {
  const auto& x = *static_cast<ZoltanPartitioner*>(data)->x_;
  for (int k = 0; k < n; ++k)
    for (int d = 0; d < dim; ++d) out[k * dim + d] = x[lids[k]][d];
  *ierr = ZOLTAN_OK;
}

void check(int code, const char* what) {
  if (code != ZOLTAN_OK && code != ZOLTAN_WARN) throw FatalError(std::string("Zoltan: ") + what + " failed");
}

}  // namespace

ZoltanPartitioner::ZoltanPartitioner(MPI_Comm comm, int dimension) : dimension_(dimension) {
  static bool initialised = false;
  if (!initialised) {
    float version = 0;
    check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
    initialised = true;
  }
  MPI_Comm_size(comm, &ranks_);
  procs_.resize(static_cast<std::size_t>(ranks_));
  zz_ = Zoltan_Create(comm);
  if (!zz_) throw FatalError("Zoltan: Zoltan_Create failed");
  Zoltan_Set_Param(zz_, "DEBUG_LEVEL", "0");
  Zoltan_Set_Param(zz_, "LB_METHOD", "RCB");
  Zoltan_Set_Param(zz_, "NUM_GID_ENTRIES", "1");
  Zoltan_Set_Param(zz_, "NUM_LID_ENTRIES", "1");
  Zoltan_Set_Param(zz_, "OBJ_WEIGHT_DIM", "1");
  Zoltan_Set_Param(zz_, "RETURN_LISTS", "NONE");  // the owners come from owner()
  Zoltan_Set_Param(zz_, "KEEP_CUTS", "1");
  Zoltan_Set_Param(zz_, "RCB_REUSE", "1");
  Zoltan_Set_Param(zz_, "IMBALANCE_TOL", "1.02");
  Zoltan_Set_Num_Obj_Fn(zz_, numObjects, this);
  Zoltan_Set_Obj_List_Fn(zz_, objectList, this);
  Zoltan_Set_Num_Geom_Fn(zz_, numGeometry, this);
  Zoltan_Set_Geom_Multi_Fn(zz_, geometry, this);
}

ZoltanPartitioner::~ZoltanPartitioner() {
  if (zz_) Zoltan_Destroy(&zz_);
}

void ZoltanPartitioner::partition(const std::vector<Vec3>& x, const std::vector<double>& weight) {
  x_ = &x;
  w_ = &weight;
  int changes = 0, gidEntries = 0, lidEntries = 0, nImport = 0, nExport = 0;
  ZOLTAN_ID_PTR importGids = nullptr, importLids = nullptr, exportGids = nullptr, exportLids = nullptr;
  int *importProcs = nullptr, *importParts = nullptr, *exportProcs = nullptr, *exportParts = nullptr;
  const int code =
      Zoltan_LB_Partition(zz_, &changes, &gidEntries, &lidEntries, &nImport, &importGids, &importLids, &importProcs,
                          &importParts, &nExport, &exportGids, &exportLids, &exportProcs, &exportParts);
  Zoltan_LB_Free_Part(&importGids, &importLids, &importProcs, &importParts);
  Zoltan_LB_Free_Part(&exportGids, &exportLids, &exportProcs, &exportParts);
  x_ = nullptr;
  w_ = nullptr;
  check(code, "Zoltan_LB_Partition (recursive coordinate bisection)");
  partitioned_ = true;
}

int ZoltanPartitioner::owner(const Vec3& x) const {
  if (!partitioned_) throw FatalError("ZoltanPartitioner::owner before a partition");
  double c[3] = {x[0], x[1], x[2]};
  int proc = 0;
  check(Zoltan_LB_Point_Assign(zz_, c, &proc), "Zoltan_LB_Point_Assign");
  return proc;
}

void ZoltanPartitioner::ranksTouching(const Vec3& lo, const Vec3& hi, std::vector<int>& out) const {
  if (!partitioned_) throw FatalError("ZoltanPartitioner::ranksTouching before a partition");
  int n = 0;
  check(Zoltan_LB_Box_Assign(zz_, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2], procs_.data(), &n), "Zoltan_LB_Box_Assign");
  out.insert(out.end(), procs_.begin(), procs_.begin() + n);
}

}  // namespace Spume
