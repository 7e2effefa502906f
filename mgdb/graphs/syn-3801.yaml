id: syn-3801
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1560
nodes:
- {id: 0, label: UNLABELED, length: 0.043535446422799016, volume: 0.005932421975754449,
  height: 0.5253164556962026}
- {id: 1, label: ARM_A, length: 0.14165008855419603, volume: 0.09582151147794687,
  height: 0.7037240873234268}
- {id: 2, label: BODY, length: 0.050324344280001786, volume: 0.056615940159917465,
  height: 0.5585443037974683}
- {id: 3, label: LEG_A, length: 0.2467411074636222, volume: 0.17848852205313387, height: 0.2658227848101265}
- {id: 4, label: LOWBODY, length: 0.021146495941541023, volume: 0.0236007222078927,
  height: 0.5506329113924051}
- {id: 5, label: BODY_ARM, length: 0.09057024354919459, volume: 0.2246582409079185,
  height: 0.6713824770414495}
- {id: 6, label: HEAD_UPARM, length: 0.10138235732748486, volume: 0.17087954604075317,
  height: 0.8921706516643226}
- {id: 7, label: UNLABELED, length: 0.01458892416923037, volume: 0.009414495744132062,
  height: 0.5569620253164556}
- {id: 8, label: LEG_B, length: 0.22198460099898867, volume: 0.16636574671137477,
  height: 0.308666017526777}
- {id: 9, label: LEG_A, length: 0.06807639129294143, volume: 0.06822285272117616,
  height: 0.5189873417721519}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
