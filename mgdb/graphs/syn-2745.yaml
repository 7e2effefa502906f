id: syn-2745
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.16980149334676786, volume: 0.0965842167255595, height: 0.8518883415435139}
- {id: 1, label: LEG_B, length: 0.23297120347391193, volume: 0.24542242210086734,
  height: 0.4322165158555472}
- {id: 2, label: BODY, length: 0.07691838283263587, volume: 0.18096155905343186, height: 0.6496647509578544}
- {id: 3, label: HEAD, length: 0.07757269447131443, volume: 0.1126458935646215, height: 0.8498985801217038}
- {id: 4, label: ARM_A, length: 0.1793883450184171, volume: 0.10857693543205912, height: 0.8039763901832865}
- {id: 5, label: LEG_A, length: 0.26334788085695293, volume: 0.2558089731234608, height: 0.25511458107424273}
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
