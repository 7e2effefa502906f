id: syn-3294
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.03326651720325368, volume: 0.002572249962172795,
  height: 0.9400352733686068}
- {id: 1, label: ARM_A, length: 0.1634004692736028, volume: 0.09956120441821759, height: 0.8945005611672279}
- {id: 2, label: UNLABELED, length: 0.01977253605732475, volume: 0.0011348161597821154,
  height: 0.9382716049382717}
- {id: 3, label: LEG_B, length: 0.25594636575127316, volume: 0.26153729762445155,
  height: 0.28074988568815723}
- {id: 4, label: BODY, length: 0.07686428555800982, volume: 0.17589650476622787, height: 0.7098765432098766}
- {id: 5, label: HEAD_UPARM, length: 0.2321258623588677, volume: 0.2229535481918596,
  height: 0.9529813501444709}
- {id: 6, label: LEG_A, length: 0.21862396379766816, volume: 0.23634437887728857,
  height: 0.47960279119699406}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
