id: syn-3554
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l+arms_forward+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.15086119212646412, volume: 0.10526634749409128,
  height: 0.7395555555555555}
- {id: 1, label: LOWBODY, length: 0.062230640592174515, volume: 0.06660202411975032,
  height: 0.5581481481481482}
- {id: 2, label: BODY, length: 0.06569420651865597, volume: 0.1205381492030786, height: 0.6469841269841269}
- {id: 3, label: LEG_B, length: 0.22533071959504558, volume: 0.2296830495121508, height: 0.2565925925925926}
- {id: 4, label: HEAD, length: 0.09189559769773928, volume: 0.1270832070783589, height: 0.8792982456140349}
- {id: 5, label: UNLABELED, length: 0.01315536591617348, volume: 0.00848433428277074,
  height: 0.5348148148148147}
- {id: 6, label: LEG_A, length: 0.21620380947119933, volume: 0.23786437185625114,
  height: 0.2763888888888889}
- {id: 7, label: ARM_A, length: 0.17462846808254767, volume: 0.10447851645354828,
  height: 0.8221052631578946}
edges:
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
- [5, 6]
