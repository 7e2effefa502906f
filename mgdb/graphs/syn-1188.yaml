id: syn-1188
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_l+lunge_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_l
  left_arm_pose: lunge_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1743148945093554, volume: 0.0819450697883836, height: 0.8370786516853931}
- {id: 1, label: BODY, length: 0.028216720476674093, volume: 0.03520936515083296,
  height: 0.6516853932584269}
- {id: 2, label: HEAD, length: 0.07906271364036879, volume: 0.11850517784781629, height: 0.7528089887640449}
- {id: 3, label: LOWBODY, length: 0.0671489478390269, volume: 0.14416929311121116,
  height: 0.5561797752808989}
- {id: 4, label: LEG_B, length: 0.2533961221180462, volume: 0.27915353444394414, height: 0.23667224480038243}
- {id: 5, label: ARM_A, length: 0.19225154391888635, volume: 0.11850517784781629,
  height: 0.7217448777263715}
- {id: 6, label: LEG_A, length: 0.2056090574976423, volume: 0.2225123818099955, height: 0.37522176227084575}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
