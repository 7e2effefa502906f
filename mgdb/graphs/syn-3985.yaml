id: syn-3985
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4320
nodes:
- {id: 0, label: LOWARM_A, length: 0.09963356348724471, volume: 0.06596682218766199,
  height: 0.6529304029304028}
- {id: 1, label: BODY_LEGS, length: 0.13057206882520142, volume: 0.3217988595127008,
  height: 0.5573038073038072}
- {id: 2, label: BODY_UPARM, length: 0.07789796037613282, volume: 0.157983411093831,
  height: 0.7692307692307692}
- {id: 3, label: LEG_A, length: 0.2288989224278618, volume: 0.13504406428201138, height: 0.183067683067683}
- {id: 4, label: LEG_B, length: 0.21356531583201457, volume: 0.12545360290305854,
  height: 0.21327457264957267}
- {id: 5, label: HEAD_UPARM, length: 0.08213870261445645, volume: 0.11612234318299634,
  height: 0.9230769230769231}
- {id: 6, label: ARM_A, length: 0.16729346643708828, volume: 0.07763089683773976,
  height: 0.7654914529914529}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
