id: syn-4103
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_B, length: 0.23301091072559943, volume: 0.20394482402990846,
  height: 0.24168297455968676}
- {id: 1, label: LOWBODY, length: 0.12273685368217949, volume: 0.3021786773237076,
  height: 0.6506849315068491}
- {id: 2, label: LEG_A, length: 0.21431948298256917, volume: 0.19620987495165657,
  height: 0.26712328767123283}
- {id: 3, label: ARM_B, length: 0.1665881621278773, volume: 0.10068325383524558, height: 0.6966007102993405}
- {id: 4, label: HEAD, length: 0.08471992847993431, volume: 0.10622663400799279, height: 0.9106327462491844}
- {id: 5, label: BODY, length: 0.015658673866012798, volume: 0.015985561428387262,
  height: 0.7975646879756468}
- {id: 6, label: ARM_A, length: 0.16296598813582744, volume: 0.07477117442310172,
  height: 0.9000326157860402}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
