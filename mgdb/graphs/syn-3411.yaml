id: syn-3411
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1655429213035432, volume: 0.09313695532604045, height: 0.8492325077690931}
- {id: 1, label: LEG_B, length: 0.21655301393409424, volume: 0.27250504186273916,
  height: 0.2758755472170106}
- {id: 2, label: BODY, length: 0.07466677892135638, volume: 0.03587361730733973, height: 0.7725105446543188}
- {id: 3, label: LOWBODY, length: 0.057372627925363406, volume: 0.1298050479740879,
  height: 0.6776173884187822}
- {id: 4, label: HEAD, length: 0.12738130362385724, volume: 0.14325001527837194, height: 0.9232360627177699}
- {id: 5, label: ARM_A, length: 0.14322770469145127, volume: 0.09283138788730673,
  height: 0.8493031358885017}
- {id: 6, label: LEG_A, length: 0.17725844812684827, volume: 0.23107009717044552,
  height: 0.46293070073557874}
- {id: 7, label: UNLABELED, length: 0.03799720147348595, volume: 0.0015278371936686427,
  height: 0.8384146341463415}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 7]
