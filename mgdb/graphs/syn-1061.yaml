id: syn-1061
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1759880816599389, volume: 0.10547384909929511, height: 0.7397260273972603}
- {id: 1, label: LEG_B, length: 0.24754017301193026, volume: 0.24071012096423292,
  height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.07961435325817066, volume: 0.20363762944913413, height: 0.6720386784850927}
- {id: 3, label: HEAD, length: 0.08130120063614137, volume: 0.11783134627099469, height: 0.9092465753424657}
- {id: 4, label: LEG_A, length: 0.2443471100450049, volume: 0.22974501784004875, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.17120908138881402, volume: 0.10260203637629449,
  height: 0.8484848484848484}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
