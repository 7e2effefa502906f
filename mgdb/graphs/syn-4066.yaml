id: syn-4066
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2430
nodes:
- {id: 0, label: LEG_B, length: 0.2729676135337334, volume: 0.2584903242342689, height: 0.29718518518518516}
- {id: 1, label: ARM_B, length: 0.14398523642167127, volume: 0.11136742278610794,
  height: 0.6138888888888889}
- {id: 2, label: LOWBODY, length: 0.05687434934631778, volume: 0.0993207740612585,
  height: 0.6533333333333333}
- {id: 3, label: LEG_A, length: 0.27589298495629194, volume: 0.22311931308471106,
  height: 0.28141843971631203}
- {id: 4, label: BODY, length: 0.019629600523708164, volume: 0.014866077149814175,
  height: 0.7399999999999999}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.10788222590663094, volume: 0.21004741765987445,
  height: 0.8799999999999999}
- {id: 6, label: ARM_A, length: 0.12276798931164656, volume: 0.08278867102396516,
  height: 0.6870175438596493}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
