os.execute("kill -SEGV $PPID")
while true do end
