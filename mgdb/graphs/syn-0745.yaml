id: syn-0745
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19433322831711808, volume: 0.10143520017265567,
  height: 0.7922794117647057}
- {id: 1, label: LEG_B, length: 0.22101626115794323, volume: 0.2608179561886263, height: 0.22497106481481483}
- {id: 2, label: BODY, length: 0.06752503770011578, volume: 0.167691809647135, height: 0.5316506410256409}
- {id: 3, label: HEAD, length: 0.08825664522653166, volume: 0.11880867594690839, height: 0.7724609375}
- {id: 4, label: LEG_A, length: 0.22122889310849186, volume: 0.2629761519369807, height: 0.22987049549549554}
- {id: 5, label: ARM_A, length: 0.20763993448979953, volume: 0.08827020610769397,
  height: 0.7536764705882352}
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
