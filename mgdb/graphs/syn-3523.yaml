id: syn-3523
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.16311157148735692, volume: 0.09813281769291196,
  height: 0.8388252977222801}
- {id: 1, label: HEAD, length: 0.08999270136293348, volume: 0.1221221826092211, height: 0.7791716447630427}
- {id: 2, label: LEG_B, length: 0.25448102340914164, volume: 0.2404374886700103, height: 0.2182163187855787}
- {id: 3, label: BODY, length: 0.013697816171528933, volume: 0.010876790138376943,
  height: 0.6678614097968937}
- {id: 4, label: LOWBODY, length: 0.07736750330269258, volume: 0.17922533083570005,
  height: 0.5698924731182796}
- {id: 5, label: LEG_A, length: 0.23339329809181011, volume: 0.23856426370173428,
  height: 0.24263674614305755}
- {id: 6, label: ARM_A, length: 0.16795608617453628, volume: 0.11064112635204545,
  height: 0.6419354838709678}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
