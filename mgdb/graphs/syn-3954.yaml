id: syn-3954
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3390
nodes:
- {id: 0, label: LEG_B, length: 0.27451319552820236, volume: 0.1719156689224362, height: 0.20349060222477947}
- {id: 1, label: BODY_ARM, length: 0.1455505782198844, volume: 0.35098906819364917,
  height: 0.6202531645569619}
- {id: 2, label: HEAD_UPARM, length: 0.12001077721162155, volume: 0.19208745445080688,
  height: 0.8858538751943149}
- {id: 3, label: LEG_A, length: 0.25846871653415115, volume: 0.17165538781884435,
  height: 0.2286054311370767}
- {id: 4, label: ARM_A, length: 0.20145673250614057, volume: 0.1133524206142634, height: 0.7370871526262184}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
