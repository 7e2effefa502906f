id: syn-1880
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.197619247925716, volume: 0.16655473472128945, height: 0.7267316017316017}
- {id: 1, label: LEG_A, length: 0.24965608116179736, volume: 0.2186510601554255, height: 0.25805194805194803}
- {id: 2, label: BODY, length: 0.07304762891423477, volume: 0.14352873452940612, height: 0.6822240259740261}
- {id: 3, label: HEAD, length: 0.07295409819916925, volume: 0.1159934759666123, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.01942086746596311, volume: 0.018900508490837572,
  height: 0.5741341991341992}
- {id: 5, label: ARM_A, length: 0.18786100640514944, volume: 0.1505324762544373, height: 0.7403909222091042}
- {id: 6, label: LEG_B, length: 0.19944106992797, volume: 0.18583900988199176, height: 0.4459905174190889}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
