# Sourced by the cluster jobscripts: MPI-IO hints for the run file on a parallel file
# system. granwave opens the run file through parallel HDF5 with MPI_INFO_NULL
# (src/parallel_io/collective_file_access.cpp), so hints reach it only from the MPI
# library's environment: a ROMIO hints file (ROMIO_HINTS) when Open MPI's io component is
# ROMIO, or OMPIO's MCA parameters when it is OMPIO. Both are set here; the library uses
# the ones of the component it runs.
#
# GRANWAVE_IO: romio (default; Lustre and GPFS are best served by ROMIO's drivers),
#              ompio (Open MPI's own), or none (leave the MPI defaults alone).
# GRANWAVE_CB_NODES: aggregators (default: one per node, SLURM_JOB_NUM_NODES or 1).
# GRANWAVE_CB_BUFFER: collective buffer per aggregator in bytes (default 16 MiB).
# GRANWAVE_STRIPES, GRANWAVE_STRIPE_SIZE: Lustre striping of a new run file (defaults 8
#              and 4 MiB); ignored elsewhere.
granwave_io_hints() {
  local dir=$1
  local mode=${GRANWAVE_IO:-romio}
  local nodes=${GRANWAVE_CB_NODES:-${SLURM_JOB_NUM_NODES:-1}}
  local buffer=${GRANWAVE_CB_BUFFER:-16777216}
  local stripes=${GRANWAVE_STRIPES:-8} stripe_size=${GRANWAVE_STRIPE_SIZE:-4194304}
  case $mode in
    none) return 0 ;;
    romio)
      # Collective buffering on for writes: each batch of /signals and every checkpoint is
      # one collective write of many small per-rank pieces, which the aggregators merge
      # into large stripe-aligned requests. Data sieving off: the pieces do not overlap.
      cat > "$dir/romio-hints" <<HINTS
romio_cb_write enable
romio_cb_read enable
romio_ds_write disable
romio_ds_read disable
cb_nodes $nodes
cb_buffer_size $buffer
striping_factor $stripes
striping_unit $stripe_size
HINTS
      export ROMIO_HINTS=$dir/romio-hints
      export OMPI_MCA_io=romio321
      ;;
    ompio)
      export OMPI_MCA_io=ompio
      export OMPI_MCA_fcoll=${GRANWAVE_FCOLL:-vulcan}
      export OMPI_MCA_io_ompio_num_aggregators=$nodes
      export OMPI_MCA_io_ompio_bytes_per_agg=$buffer
      export OMPI_MCA_fs_lustre_stripe_width=$stripes
      export OMPI_MCA_fs_lustre_stripe_size=$stripe_size
      ;;
    *)
      echo "GRANWAVE_IO must be romio, ompio or none, not '$mode'" >&2
      return 2
      ;;
  esac
  # Lustre: stripe the output directory, so that a run file created in it spreads over
  # the object servers (the hints above only stripe files MPI-IO itself creates).
  if command -v lfs > /dev/null 2>&1 && lfs getstripe -d "$dir" > /dev/null 2>&1; then
    lfs setstripe -c "$stripes" -S "$stripe_size" "$dir" || true
  fi
}

# Sets out_dir to the job's output directory ($GRANWAVE_OUTPUT_DIR, else
# $SCRATCH/granwave, else REPO/results), creates it and applies the hints above to it.
# In this shell, not a subshell: the hints are environment variables of the launch.
#   granwave_output_dir REPO
granwave_output_dir() {
  out_dir=${GRANWAVE_OUTPUT_DIR:-${SCRATCH:+$SCRATCH/granwave}}
  out_dir=${out_dir:-$1/results}
  mkdir -p "$out_dir"
  granwave_io_hints "$out_dir"
}
