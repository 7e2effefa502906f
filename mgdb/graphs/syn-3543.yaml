id: syn-3543
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1579155888657418, volume: 0.11006573789276883, height: 0.6303030303030303}
- {id: 1, label: LEG_B, length: 0.2406872536040141, volume: 0.24678849285326582, height: 0.21868686868686868}
- {id: 2, label: LOWBODY, length: 0.07692019805912417, volume: 0.1736927808937941,
  height: 0.5397727272727273}
- {id: 3, label: UNLABELED, length: 0.012220866982274075, volume: 0.004523249502442555,
  height: 0.6477272727272727}
- {id: 4, label: HEAD, length: 0.11865282691986251, volume: 0.13853205476147398, height: 0.7294137022397892}
- {id: 5, label: LEG_A, length: 0.2309383346126441, volume: 0.23792292382847838, height: 0.23555871212121213}
- {id: 6, label: BODY, length: 0.011322012854615348, volume: 0.012061998673180146,
  height: 0.6641414141414141}
- {id: 7, label: ARM_A, length: 0.15134291810172398, volume: 0.07641276159459623,
  height: 0.8353535353535352}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 7]
- [6, 7]
