id: syn-3108
topology: ARM_C+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_C, length: 0.3994525347154753, volume: 0.19806936002860207, height: 0.7959042797975149}
- {id: 1, label: LOWBODY, length: 0.07307138786080843, volume: 0.04304612084376117,
  height: 0.6981707317073171}
- {id: 2, label: BODY_LEGS, length: 0.369193525050368, volume: 0.5737575974258133,
  height: 0.3359756097560976}
- {id: 3, label: BODY, length: 0.057259588974665016, volume: 0.055345012513407225,
  height: 0.7452574525745257}
- {id: 4, label: HEAD, length: 0.10102296339868319, volume: 0.12978190918841614, height: 0.9077743902439025}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
