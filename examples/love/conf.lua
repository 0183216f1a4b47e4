function love.conf(t)
  t.identity = "kpmp-demo"
  t.window.title = "kpmp: knowledge-oriented physics-based planning"
  t.window.width = 1000
  t.window.height = 640
  t.modules.joystick = false
  t.modules.audio = false
  t.modules.sound = false
end
