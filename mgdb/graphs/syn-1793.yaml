id: syn-1793
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.022802969097033922, volume: 0.0005782575173477255,
  height: 0.6244588744588743}
- {id: 1, label: ARM_B, length: 0.17257579846199106, volume: 0.1056283731688512, height: 0.7544836116264687}
- {id: 2, label: LEG_B, length: 0.25032347522962684, volume: 0.24951811873554358,
  height: 0.258008658008658}
- {id: 3, label: BODY, length: 0.08131906272549173, volume: 0.17665767154973014, height: 0.6820887445887445}
- {id: 4, label: HEAD, length: 0.07766487946564828, volume: 0.11941017733230533, height: 0.9017857142857142}
- {id: 5, label: LEG_A, length: 0.21792670655348664, volume: 0.24344641480339246,
  height: 0.4513970877607241}
- {id: 6, label: ARM_A, length: 0.1773871084667214, volume: 0.1047609868928296, height: 0.7402597402597402}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
