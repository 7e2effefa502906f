id: syn-2601
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15694401296177213, volume: 0.09126688650143601,
  height: 0.6039855072463768}
- {id: 1, label: HEAD, length: 0.0775789578835847, volume: 0.11254121901925325, height: 0.7764945652173914}
- {id: 2, label: BODY, length: 0.09118807497152592, volume: 0.20327624720774384, height: 0.5871696504688833}
- {id: 3, label: ARM_A, length: 0.19329510002665126, volume: 0.1052015743006063, height: 0.8497442455242967}
- {id: 4, label: LEG_B, length: 0.2394528848185662, volume: 0.2585895117540687, height: 0.24984582176996606}
- {id: 5, label: LEG_A, length: 0.24154096933789965, volume: 0.22912456121689181,
  height: 0.23716787439613532}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
