# Short texts a person types: notes, reminders, headings, messages.
pools:
  short_notes:
    - Call the dentist before noon
    - Pick up dry cleaning on Thursday
    - Renew the car insurance by the 30th
    - Ask Maria about the Q3 numbers
    - Water the plants every other day
    - Book flights for the conference
    - Buy milk, eggs and coffee beans
    - Send the signed lease back to the landlord
    - Back up the laptop this weekend
    - Cancel the gym trial before Friday
    - Return library books on Monday
    - Pay the electricity bill
    - Print boarding passes
    - Schedule the team retrospective
    - Order a birthday gift for Sam
    - Check tire pressure
  todo_items: [Buy groceries, Call mom, Submit expense report, Renew passport, Clean the garage, Pay rent, Book a haircut, Update resume, Fix the leaky faucet, Plan weekend trip, Email the landlord, Replace smoke detector battery, Sign up for yoga class, Order printer ink, Walk the dog, Prepare slides for Monday]
  headings: [Meeting Notes, Weekly Goals, Reading List, Packing List, Project Ideas, Grocery List, Gift Ideas, Travel Plans, Book Club, Recipes to Try, Q3 Priorities, Garden Plan]
  sentences:
    - The meeting has been moved to Thursday at 3 PM.
    - Please bring your laptop and charger.
    - The quick brown fox jumps over the lazy dog.
    - All invoices must be submitted by the end of the month.
    - Remember to lock the back door before leaving.
    - Lunch will be provided for all attendees.
    - The server will be down for maintenance on Sunday.
    - Our new office address is 400 Broad Street.
    - Thank you for your order; it will ship tomorrow.
    - The library closes early on public holidays.
    - Parking is available behind the building.
    - Tickets go on sale next Monday at 9 AM.
  words: [budget, deadline, invoice, draft, vacation, agenda, prototype, summary, contract, schedule, warranty, receipt]
