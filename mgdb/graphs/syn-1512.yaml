id: syn-1512
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18170400107529805, volume: 0.0938208995062058, height: 0.8502264019505398}
- {id: 1, label: LEG_B, length: 0.254252250608847, volume: 0.2460963565994929, height: 0.22189614412651823}
- {id: 2, label: BODY, length: 0.09115024201307895, volume: 0.22754570932870682, height: 0.5806726266496381}
- {id: 3, label: HEAD, length: 0.0710105712516139, volume: 0.11063659415454424, height: 0.7750410509031198}
- {id: 4, label: ARM_A, length: 0.17075348171623017, volume: 0.10009342052582411,
  height: 0.6490147783251232}
- {id: 5, label: LEG_A, length: 0.23112945333493196, volume: 0.22180701988522622,
  height: 0.23505301612759505}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
