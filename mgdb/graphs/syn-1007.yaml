id: syn-1007
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17059298780906754, volume: 0.11672552748347369,
  height: 0.6274509803921569}
- {id: 1, label: LOWBODY, length: 0.0682785031068235, volume: 0.1371909807117631,
  height: 0.5764705882352941}
- {id: 2, label: BODY, length: 0.019998310550721852, volume: 0.01602825319206737,
  height: 0.6647058823529411}
- {id: 3, label: HEAD, length: 0.09426950396790672, volume: 0.12940324187267951, height: 0.7705882352941177}
- {id: 4, label: ARM_A, length: 0.16781577192201247, volume: 0.10060671918862628,
  height: 0.8411764705882354}
- {id: 5, label: LEG_B, length: 0.2663641004045907, volume: 0.2745630716290863, height: 0.2478097622027534}
- {id: 6, label: LEG_A, length: 0.21268082223887735, volume: 0.22548220592230372,
  height: 0.3928792569659444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
