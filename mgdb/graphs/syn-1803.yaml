id: syn-1803
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1650916296605025, volume: 0.09711437062601862, height: 0.8611925708699901}
- {id: 1, label: BODY, length: 0.07805200509486243, volume: 0.19442047742306587, height: 0.6600378787878787}
- {id: 2, label: HEAD, length: 0.1337066225430797, volume: 0.1252995877672323, height: 0.9458874458874458}
- {id: 3, label: LEG_B, length: 0.23665990139666615, volume: 0.25577605215223853,
  height: 0.27343199436222687}
- {id: 4, label: ARM_A, length: 0.1650916296605024, volume: 0.09548461317227495, height: 0.8611925708699901}
- {id: 5, label: LEG_A, length: 0.22139821164438678, volume: 0.23190489885916982,
  height: 0.2857142857142857}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
