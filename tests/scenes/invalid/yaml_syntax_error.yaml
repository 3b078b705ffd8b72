# Invalid scene: broken YAML (an unclosed flow mapping).
# expect: 
# expect-line: 7
name: broken
domain:
  box: {min: {x: 0, y: 0}, max: {x: 1, y: 1}
resolution:
  dx: 0.01
