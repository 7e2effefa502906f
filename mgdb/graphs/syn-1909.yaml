id: syn-1909
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.18722271084544662, volume: 0.10699388883499852,
  height: 0.8323529411764706}
- {id: 1, label: LEG_B, length: 0.22300195009539603, volume: 0.2429915607721408, height: 0.4143222506393862}
- {id: 2, label: BODY, length: 0.0763903152480131, volume: 0.17470171694635753, height: 0.6183823529411765}
- {id: 3, label: HEAD, length: 0.0760559734044173, volume: 0.1204772528858279, height: 0.8169117647058823}
- {id: 4, label: LEG_A, length: 0.2459977504485574, volume: 0.25084877291686875, height: 0.23898500576701268}
- {id: 5, label: ARM_A, length: 0.1690007172917424, volume: 0.10340479192938207, height: 0.6834733893557424}
- {id: 6, label: UNLABELED, length: 0.022330582666427186, volume: 0.0005820157144242893,
  height: 0.5656862745098038}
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
- [5, 6]
