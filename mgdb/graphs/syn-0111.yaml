id: syn-0111
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16789621943770333, volume: 0.10731234866828089,
  height: 0.7694805194805193}
- {id: 1, label: LEG_B, length: 0.2703946685572351, volume: 0.25772397094431, height: 0.26935064935064934}
- {id: 2, label: BODY, length: 0.08276063522064585, volume: 0.17278450363196127, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.07873620871417876, volume: 0.11757869249394674, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.23512615607591314, volume: 0.23544794188861987,
  height: 0.45708639186900063}
- {id: 5, label: ARM_A, length: 0.16508611199432371, volume: 0.10915254237288137,
  height: 0.7699443413729128}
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
