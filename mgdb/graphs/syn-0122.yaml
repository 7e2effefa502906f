id: syn-0122
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16907065303186855, volume: 0.09254307783719548,
  height: 0.6900584795321638}
- {id: 1, label: LEG_B, length: 0.25264172394832424, volume: 0.2617349970291147, height: 0.2442289935364727}
- {id: 2, label: BODY, length: 0.08550319688814247, volume: 0.2103386809269162, height: 0.606359649122807}
- {id: 3, label: HEAD, length: 0.07881018244018609, volume: 0.09893048128342247, height: 0.8847117794486216}
- {id: 4, label: LEG_A, length: 0.24490359065961, volume: 0.24688057040998218, height: 0.24376731301939053}
- {id: 5, label: ARM_A, length: 0.16907065303186858, volume: 0.089572192513369, height: 0.6900584795321638}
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
