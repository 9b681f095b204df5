-- SIGABRT, as abort() would send (AddressSanitizer intercepts SIGSEGV itself)
os.execute("kill -ABRT $PPID")
while true do end
