id: syn-1817
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17210663825168293, volume: 0.11417102315160568,
  height: 0.6493271221532092}
- {id: 1, label: LEG_B, length: 0.25574451799600884, volume: 0.23693054518297238,
  height: 0.2560386473429951}
- {id: 2, label: BODY, length: 0.08431544574313789, volume: 0.19174757281553398, height: 0.6317934782608696}
- {id: 3, label: LEG_A, length: 0.2480162540658039, volume: 0.23963778939507094, height: 0.2790697674418605}
- {id: 4, label: HEAD, length: 0.08517171920020636, volume: 0.12359970126960419, height: 0.8899456521739131}
- {id: 5, label: ARM_A, length: 0.15464542474316012, volume: 0.09391336818521286,
  height: 0.6780936454849499}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
